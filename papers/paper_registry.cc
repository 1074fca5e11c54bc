#include "ocplab/papers/paper_registry.h"

#include "ocplab/papers/formation_reproduction.h"
#include "ocplab/papers/geo_reproduction.h"
#include "ocplab/papers/leo_case_pool.h"
#include "ocplab/papers/leo_reproduction.h"
#include "ocplab/papers/thruster_attitude_reproduction.h"

namespace ocplab::papers {

std::vector<bench::PaperEntry> Papers() {
  return {
      {"leo-altitude", ReproduceLeoPaper, ServeLeoTasks, CheckLeoCases, LeoRunFinished},
      {"formation-keeping", ReproduceFormationKeeping},
      {"geo-station-keeping", ReproduceGeoStationKeeping},
      {"thruster-attitude", ReproduceThrusterAttitude},
  };
}

}  // namespace ocplab::papers
