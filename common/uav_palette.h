#pragma once
// The colours UAV slots 0, 1, 2, ... are drawn in, wherever they are drawn (the video, sumo-gui):
// distinct, colour-blind-friendly hues, as 8-bit RGB, so a slot looks the same in both.
namespace standoff::common {

struct Rgb {
  int r, g, b;
};

inline Rgb uavRgb(int slot) {
  static const Rgb colours[] = {{40, 190, 255},  {240, 90, 230},  {255, 220, 60},
                                {120, 255, 120}, {255, 255, 255}, {255, 120, 40}};
  return colours[static_cast<unsigned>(slot) % 6];
}

}  // namespace standoff::common
