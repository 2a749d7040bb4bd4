#pragma once
// Colours and line widths of the map, shared by the background, the inset and the overlays.
#include <opencv2/core.hpp>

#include "common/uav_palette.h"

#include "sumo_net/road_network.h"

namespace standoff::render::style {

inline const cv::Scalar kGround{34, 30, 27};        // BGR: dark blue-grey land
inline const cv::Scalar kJunction{92, 88, 84};      // junction areas: like minor roads
inline const cv::Scalar kBuilding{58, 52, 48};      // building footprints (radar.occlusion)
inline const cv::Scalar kBlockedLook{60, 60, 230};  // a radar look a building blocked (BGR red)
inline const cv::Scalar kMinorRoad{92, 88, 84};     // <= 50 km/h
inline const cv::Scalar kArterial{96, 142, 164};    // 50-80 km/h: muted sand
inline const cv::Scalar kHighway{70, 150, 214};     // > 80 km/h: amber
inline const cv::Scalar kCasing{22, 20, 18};        // outline under the roads
inline const cv::Scalar kHudBackground{18, 16, 14};
inline const cv::Scalar kText{235, 235, 235};
inline const cv::Scalar kTextDim{170, 170, 170};
inline const cv::Scalar kTarget{60, 60, 235};     // red car
inline const cv::Scalar kTraffic{205, 180, 150};  // the other vehicles: pale steel blue
// Traffic-light aspects (SUMO's state characters): stop, amber, go.
inline const cv::Scalar kSignalStop{40, 40, 225};
inline const cv::Scalar kSignalAmber{0, 190, 255};
inline const cv::Scalar kSignalGo{70, 205, 70};
inline const cv::Scalar kEstimate{80, 235, 255};  // yellow estimate and its ellipse
inline const cv::Scalar kStandoffCircle{120, 220, 120};
inline const cv::Scalar kLost{128, 128, 128};

inline cv::Scalar roadColour(double speed_mps) {
  if (speed_mps > 80 / 3.6 + 0.1) return kHighway;
  if (speed_mps > 50 / 3.6 + 0.1) return kArterial;
  return kMinorRoad;
}

// Distinct, colour-blind-friendly hues for UAV 0, 1, 2, ... (BGR).
inline cv::Scalar uavColour(int index) {
  const common::Rgb c = common::uavRgb(index);
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

}  // namespace standoff::render::style
