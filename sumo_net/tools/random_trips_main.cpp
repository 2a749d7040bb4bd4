// sumo_net_random_trips: writes background trips for a network, for plain `sumo` runs such as
// scripts/build-default-network --verify.
//   sumo_net_random_trips --net N --output F [--seed S] [--begin B] [--end E] [--period P]
//                         [--min-distance D] [--prefix ID]
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "sumo_net/random_trips.h"
#include "sumo_net/road_network.h"

int main(int argc, char** argv) {
  std::string net_path, output;
  uint64_t seed = 1;
  standoff::sumo_net::TripOptions options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--net")
      net_path = value;
    else if (key == "--output")
      output = value;
    else if (key == "--seed")
      seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (key == "--begin")
      options.begin_s = std::atof(value.c_str());
    else if (key == "--end")
      options.end_s = std::atof(value.c_str());
    else if (key == "--period")
      options.period_s = std::atof(value.c_str());
    else if (key == "--min-distance")
      options.min_distance_m = std::atof(value.c_str());
    else if (key == "--prefix")
      options.id_prefix = value;
    else {
      std::cerr << "sumo_net_random_trips: unknown option " << key << "\n";
      return 2;
    }
  }
  if (net_path.empty() || output.empty() || argc % 2 == 0) {
    std::cerr << "usage: sumo_net_random_trips --net N --output F [--seed S] [--begin B] "
                 "[--end E] [--period P] [--min-distance D] [--prefix ID]\n";
    return 2;
  }
  try {
    const auto net = standoff::sumo_net::loadRoadNetwork(net_path);
    standoff::sumo_net::writeRandomTrips(net, options, seed, output);
    std::cerr << "wrote " << output << "\n";
  } catch (const std::exception& e) {
    std::cerr << "sumo_net_random_trips: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
