// Built when CMake finds no MPI: campaigns run on threads only.
#include <stdexcept>

#include "campaign_mpi.hpp"

namespace mrm::app {

MpiSession::MpiSession(MpiPrestart*) {
  if (launched_by_mpi())
    throw std::runtime_error(
        "started by mpirun, but this mrm-ftc was built without MPI (install libopenmpi-dev "
        "and rebuild): every rank would run the whole campaign");
}

MpiSession::~MpiSession() = default;

MpiPrestart::MpiPrestart(const std::string&, int, int, bool, bool) {}  // none without MPI
MpiPrestart::~MpiPrestart() = default;
void MpiPrestart::before_init() {}
void MpiPrestart::after_init() {}
void MpiPrestart::join() {}
std::vector<std::vector<EpisodeRow>> MpiPrestart::rows() { return {}; }

int mpi_validate_campaign(const MpiSession&, const CampaignSpec&, int, const CheckProgress&) {
  throw std::logic_error("mpi_validate_campaign without MPI");
}

int mpi_load_failed(const MpiSession&) { throw std::logic_error("mpi_load_failed without MPI"); }

void mpi_stop_ranks(const MpiSession&) { throw std::logic_error("mpi_stop_ranks without MPI"); }

void mpi_run_episodes(const MpiSession&, const CampaignSpec&, int, int, int, const std::vector<long>&,
                      const std::function<void(std::vector<EpisodeRow>&&)>&, MpiPrestart*) {
  throw std::logic_error("mpi_run_episodes without MPI");
}

}  // namespace mrm::app
