#pragma once
// Campaigns across processes (MPI, optional at build time): the one place that knows MPI. The
// library's campaign job (mrm/campaign/job.hpp) takes mpi_run_episodes as its distributor. The binary runs without
// mpirun: MPI is initialized only when the environment says mpirun/mpiexec started this process. Under `mpirun -n R`,
// rank 0 hands out episode indices one at a time to whichever rank asks (and runs episodes itself on its own threads
// meanwhile); the others send back each episode's rows. Only rank 0 writes anything.
#include <atomic>
#include <cstdlib>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mrm/campaign/campaign.hpp"
#include "mrm/simulation/lockstep.hpp"

namespace mrm::app {

// Whether mpirun/mpiexec started this process (OpenMPI, MPICH or PMIx environment variables).
inline bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

// MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread calls MPI) when launched_by_mpi(),
// MPI_Finalize at the end; rank 0 of 1 otherwise. Throws when launched by mpirun but built
// without MPI (every rank would run the whole campaign). With OpenMPI, asks for its ob1
// point-to-point layer (OMPI_MCA_pml=ob1) unless OMPI_MCA_pml is set (mpirun --mca pml X sets it):
// the default selection probes the cm layer's fabric libraries first, which cost ~0.2 s of
// MPI_Init on every rank (docs/performance.md), and a campaign's messages are few and small.
class MpiPrestart;

class MpiSession {
 public:
  // With a prestart, its batch runs while MPI_Init_thread waits (MpiPrestart); joined before MPI_Finalize.
  explicit MpiSession(MpiPrestart* prestart = nullptr);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }

 private:
  int rank_ = 0, size_ = 1;
  bool initialized_ = false;
  MpiPrestart* prestart_ = nullptr;
};

// This rank's first batch, run while MPI_Init_thread waits (it mostly waits: docs/performance.md,
// "MPI at scale"). Started from the rank and size that mpirun puts in the environment, before
// MPI is initialized: the episodes r, r + R, r + 2R, ... of the campaign (the first
// min(lanes, ceil(N / R)) of them: disjoint between the ranks whatever each rank's
// lanes), in lockstep on a thread. MPI_Init_thread runs only inside the batch's first lockstep
// loop, which allocates nothing (LockstepWindow): OpenMPI may patch munmap and the other memory
// functions in MPI_Init, which a thread calling them meanwhile could meet half-written. Each rank
// tells rank 0 which episodes it ran (mpi_run_episodes hands out the others) and sends their rows.
class MpiPrestart {
 public:
  MpiPrestart() = default;  // none
  // None unless under mpirun with the rank and size in the environment (OpenMPI's
  // OMPI_COMM_WORLD_RANK/SIZE, MPICH's PMI_RANK/PMI_SIZE), more than one rank, one worker, not
  // --resume (only rank 0 knows what is left) nor --isolate, a campaign that loads and batches.
  MpiPrestart(const std::string& file, int workers, int lanes, bool resume, bool isolate);
  ~MpiPrestart();
  MpiPrestart(const MpiPrestart&) = delete;
  MpiPrestart& operator=(const MpiPrestart&) = delete;
  // MpiSession's, around MPI_Init_thread: starts the batch and waits until its first lockstep loop
  // runs (or the batch has ended); then lets the loop end.
  void before_init();
  void after_init();
  int env_rank() const noexcept { return rank_; }
  int env_size() const noexcept { return size_; }
  // The episodes this rank runs before the hand-out (empty: none).
  const std::vector<long>& episodes() const noexcept { return episodes_; }
  // The batch's rows, in the order of episodes() (waits for the batch; rethrows what it threw).
  std::vector<std::vector<EpisodeRow>> rows();
  void join();

 private:
  int rank_ = -1, size_ = 0;
  CampaignSpec spec_;
  std::vector<long> episodes_;
  std::vector<std::vector<EpisodeRow>> rows_;
  std::exception_ptr error_;
  std::atomic<int> state_{0};  // 0 not started, 1 in the loop (MPI_Init may run), 2 go on, 3 ended
  LockstepWindow window_;
  std::thread thread_;
};

// The campaign's pre-check split across the ranks (every rank calls it): rank r checks episode 0
// and the episodes e with e % size() == r (check_campaign_share), then the ranks agree on the
// lowest bad episode. Returns the joint count; when an episode is bad, throws on every rank, and
// on rank 0 the InputError validate_campaign would throw (rank 0 checks the bad episode again
// when it was another rank's), so that only rank 0 need print it.
// When a rank could not load the campaign (it called mpi_load_failed instead), throws
// MpiStoppedByAnotherRank on every rank that could.
int mpi_validate_campaign(const MpiSession& mpi, const CampaignSpec& spec, int workers, const CheckProgress& progress);

// Called instead of mpi_validate_campaign by a rank that could not load the campaign (every rank
// calls one of the two: they agree in one collective, so that none waits for a rank that has
// stopped). Returns the lowest rank that could not: the one that says why (rank 0 with the message
// of the threaded run; another rank, whose files may differ from rank 0's, with its rank in front).
int mpi_load_failed(const MpiSession& mpi);

// Thrown where a rank stops because another one could not load the campaign and says so itself:
// exit 2, no message of this rank's.
struct MpiStoppedByAnotherRank : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Rank 0, when it fails after mpi_validate_campaign and before mpi_run_episodes (e.g. --resume
// without a journal, DIR unusable): tells every other rank to stop (they wait for work).
// Also receives the rows of what they ran before the hand-out (MpiPrestart).
void mpi_stop_ranks(const MpiSession& mpi);

// Rank 0: runs the episodes `todo` on `workers` local threads and on the other ranks, calling
// done() for each finished episode (one call at a time, from any thread). Other ranks: run what
// rank 0 hands out until it says stop. Rank 0 hands out batches of up to `lanes` episodes (at
// most each worker's share; 1 when the campaign cannot batch, campaign_batches), which a rank
// runs in lockstep (run_episode_batch): the rows are those of one at a time. The other ranks take
// what rank 0 sends, whatever their own `lanes`. Needs size() > 1.
// With a prestart (every rank's, or null), the episodes each rank ran before the hand-out are
// not handed out again, and their rows come to done() too.
void mpi_run_episodes(const MpiSession& mpi, const CampaignSpec& spec, int dof, int workers, int lanes,
                      const std::vector<long>& todo, const std::function<void(std::vector<EpisodeRow>&&)>& done,
                      MpiPrestart* prestart = nullptr);

}  // namespace mrm::app
