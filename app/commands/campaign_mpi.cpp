// MPI distribution of a campaign's episodes (built when CMake finds MPI).
#include "campaign_mpi.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/simulation/lockstep.hpp"

namespace mrm::app {
namespace {

constexpr int kTagAsk = 1;   // worker -> 0: the first request (the episodes it ran before, MpiPrestart)
constexpr int kTagRows = 2;  // worker -> 0: a batch's rows (and a request for the next batch)
constexpr int kTagWork = 3;  // 0 -> worker: a batch, 1 to `lanes` episode indices, or one -1 = stop
// Rank 0 polls for messages instead of blocking in MPI_Recv, which in OpenMPI spins a core that
// rank 0's own episode thread needs. Every 2 ms: a batch takes tenths of a second, so a rank
// waits about 1 ms a batch for its next one, and rank 0's episodes lose little to the polling
// (every 200 us, rank 0's batches took about 8 % longer than rank 1's: it ended last).
constexpr auto kPollInterval = std::chrono::milliseconds(2);

// [episode, then per controller: controller index, metrics...]
std::size_t message_size(const CampaignSpec& spec, int dof) {
  return 1 + spec.controllers.size() * (1 + packed_metric_size(dof));
}

// Appends one episode's rows to buf (a batch's message is its episodes' packs one after another).
void pack(const std::vector<EpisodeRow>& rows, std::vector<double>& buf) {
  buf.push_back(static_cast<double>(rows.front().episode));
  for (const auto& r : rows) {
    buf.push_back(static_cast<double>(r.controller));
    const std::size_t at = buf.size();
    buf.resize(at + packed_metric_size(r.metrics.dof()));
    pack_metrics(r.metrics, buf.data() + at);
  }
}

// The rows of the episode packed at buf[at..].
std::vector<EpisodeRow> unpack(const double* buf, std::size_t controllers, int dof) {
  const std::size_t width = packed_metric_size(dof);
  std::vector<EpisodeRow> rows(controllers);
  std::size_t k = 1;
  for (auto& r : rows) {
    r.episode = static_cast<long>(buf[0]);
    r.controller = static_cast<std::size_t>(buf[k++]);
    if (!unpack_metrics(buf + k, dof, r.metrics))
      throw std::runtime_error("campaign (MPI): a malformed row from another rank");
    k += width;
  }
  return rows;
}

// A rank other than 0: asks for work, runs each batch rank 0 sends (in lockstep when it holds
// more than one episode: run_episode_batch, the same rows as run_episode), sends its rows back.
// With a prestart, the first request names the episodes it ran (MpiPrestart), and their rows
// follow as a batch's would.
void serve(const CampaignSpec& spec, int dof, int rank, MpiPrestart* prestart) {
  std::vector<double> buf;
  // Room for any batch rank 0 may send: its lane width need not be this rank's.
  std::vector<long long> batch(static_cast<std::size_t>(kMaxLanes));
  std::vector<long> episodes;
  const std::vector<long> ran = prestart ? prestart->episodes() : std::vector<long>{};
  const std::vector<long long> claim(ran.begin(), ran.end());
  MPI_Send(claim.data(), static_cast<int>(claim.size()), MPI_LONG_LONG, 0, kTagAsk, MPI_COMM_WORLD);
  if (!ran.empty()) {
    try {
      for (const auto& rows : prestart->rows()) pack(rows, buf);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mrm-ftc campaign (rank %d): episode %ld (of its first batch of %zu): %s\n", rank, ran[0],
                   ran.size(), e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    if (buf.size() != ran.size() * message_size(spec, dof)) {
      std::fprintf(stderr, "mrm-ftc campaign: episode %ld's batch has another joint count\n", ran[0]);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, kTagRows, MPI_COMM_WORLD);
  }
  for (;;) {
    MPI_Status st;
    MPI_Recv(batch.data(), kMaxLanes, MPI_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, &st);
    int n = 0;
    MPI_Get_count(&st, MPI_LONG_LONG, &n);
    if (n < 1 || batch[0] < 0) return;
    episodes.assign(batch.begin(), batch.begin() + n);
    buf.clear();
    try {
      if (n == 1) {
        pack(run_episode(spec, episodes[0]), buf);
      } else {
        for (const auto& rows : run_episode_batch(spec, episodes, n)) pack(rows, buf);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mrm-ftc campaign (rank %d): episode %lld (of a batch of %d): %s\n", rank, batch[0], n,
                   e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    if (buf.size() != static_cast<std::size_t>(n) * message_size(spec, dof)) {
      std::fprintf(stderr, "mrm-ftc campaign: episode %lld's batch has another joint count\n", batch[0]);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, kTagRows, MPI_COMM_WORLD);
  }
}

}  // namespace

MpiSession::MpiSession(MpiPrestart* prestart) : prestart_(prestart) {
  if (!launched_by_mpi()) return;
#ifdef OPEN_MPI
  setenv("OMPI_MCA_pml", "ob1", 0);  // not replacing the user's choice (campaign_mpi.hpp)
#endif
  int provided = 0;
  if (prestart) prestart->before_init();
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (prestart) prestart->after_init();
  initialized_ = true;
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (prestart && !prestart->episodes().empty() && (prestart->env_rank() != rank_ || prestart->env_size() != size_)) {
    std::fprintf(stderr, "mrm-ftc campaign: the environment said rank %d of %d, MPI says %d of %d\n",
                 prestart->env_rank(), prestart->env_size(), rank_, size_);
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

MpiSession::~MpiSession() {
  if (prestart_) prestart_->join();  // (an error's way out: the batch may still run)
  if (initialized_) MPI_Finalize();
}

namespace {
// The rank and size mpirun put in the environment, or false.
bool env_rank_and_size(int& rank, int& size) {
  for (auto [r, n] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const char* rv = std::getenv(r);
    const char* nv = std::getenv(n);
    if (!rv || !nv) continue;
    char* end = nullptr;
    const long a = std::strtol(rv, &end, 10);
    if (*rv == '\0' || *end != '\0') return false;
    const long b = std::strtol(nv, &end, 10);
    if (*nv == '\0' || *end != '\0' || a < 0 || b < 1 || a >= b || b > 1'000'000) return false;
    rank = static_cast<int>(a);
    size = static_cast<int>(b);
    return true;
  }
  return false;
}
}  // namespace

MpiPrestart::MpiPrestart(const std::string& file, int workers, int lanes, bool resume, bool isolate) {
  if (!launched_by_mpi() || workers > 1 || resume || isolate || lanes < 2 || lanes > kMaxLanes) return;
  if (!env_rank_and_size(rank_, size_) || size_ < 2) return;
  long n = 0;
  try {
    spec_ = load_campaign_file(file);
    if (!campaign_batches(spec_)) return;  // (it may build episode 0's scenario)
    n = spec_.episode_count();
  } catch (const std::exception&) {
    return;  // said after MPI_Init, as without a prestart (mpi_load_failed, the pre-check)
  }
  // The hand-out's first round (mpi_run_episodes: batches of the full width, the last round split).
  const int width = static_cast<int>(std::min<long>(lanes, (n + size_ - 1) / size_));
  if (width < 2) return;
  for (long e = rank_; e < n && static_cast<int>(episodes_.size()) < width; e += size_) episodes_.push_back(e);
  window_.entered = [this] {  // MPI_Init may run from here
    state_ = 1;
    state_.notify_all();
  };
  window_.leaving = [this] {  // until it has returned
    for (int s = state_.load(); s == 1; s = state_.load()) state_.wait(s);
  };
}

MpiPrestart::~MpiPrestart() { join(); }

void MpiPrestart::before_init() {
  if (episodes_.empty()) return;
  thread_ = std::thread([this] {
    try {
      set_lockstep_window_on_this_thread(&window_);
      rows_ = run_episode_batch(spec_, episodes_, static_cast<int>(episodes_.size()));
    } catch (...) {
      error_ = std::current_exception();
    }
    set_lockstep_window_on_this_thread(nullptr);
    state_ = 3;
    state_.notify_all();
  });
  // Until the batch's first lockstep loop runs (it made its allocations) or the batch ended.
  for (int s = state_.load(); s == 0; s = state_.load()) state_.wait(s);
}

void MpiPrestart::after_init() {
  int in_loop = 1;
  if (state_.compare_exchange_strong(in_loop, 2)) state_.notify_all();
}

void MpiPrestart::join() {
  after_init();  // (never left waiting)
  if (thread_.joinable()) thread_.join();
}

std::vector<std::vector<EpisodeRow>> MpiPrestart::rows() {
  join();
  if (error_) std::rethrow_exception(error_);
  return std::move(rows_);
}

int mpi_validate_campaign(const MpiSession& mpi, const CampaignSpec& spec, int workers, const CheckProgress& progress) {
  const CampaignShareCheck mine = check_campaign_share(spec, workers, mpi.size(), mpi.rank(), progress);
  long first_bad = mine.first_bad;
  MPI_Allreduce(MPI_IN_PLACE, &first_bad, 1, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
  if (first_bad < 0)  // mpi_load_failed's rank - size
    throw MpiStoppedByAnotherRank("campaign (MPI): rank " + std::to_string(first_bad + mpi.size()) +
                                  " could not load the campaign");
  if (first_bad >= spec.episode_count()) return mine.dof;
  if (first_bad == mine.first_bad) std::rethrow_exception(mine.error);
  if (mpi.rank() == 0) {
    // Another rank's episode: the check is a pure function of (spec, episode), so rank 0 finds
    // the same error (the share of stride n and offset first_bad is that episode alone, after 0).
    const CampaignShareCheck again = check_campaign_share(spec, 1, spec.episode_count(), first_bad);
    if (again.error) std::rethrow_exception(again.error);
    throw std::logic_error("campaign (MPI): episode " + std::to_string(first_bad) +
                           " failed its check on another rank and passed it on rank 0");
  }
  throw InputError(spec.file, 0, "", "episode " + std::to_string(first_bad) + " to pass its check (rank 0 says why)");
}

int mpi_load_failed(const MpiSession& mpi) {
  // mpi_validate_campaign's collective, with rank - size (< 0, the lowest rank the smallest) for
  // the first bad episode: the ranks that loaded the campaign see that one did not.
  long lowest = mpi.rank() - mpi.size();
  MPI_Allreduce(MPI_IN_PLACE, &lowest, 1, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
  return static_cast<int>(lowest + mpi.size());
}

namespace {
// Rank 0: the next first request of any other rank (serve() sends it before anything else): the
// episodes that rank ran while MPI_Init waited (MpiPrestart; empty: none). `source` is its rank.
std::vector<long long> receive_first_request(int& source) {
  MPI_Status st;
  MPI_Probe(MPI_ANY_SOURCE, kTagAsk, MPI_COMM_WORLD, &st);
  int count = 0;
  MPI_Get_count(&st, MPI_LONG_LONG, &count);
  std::vector<long long> episodes(static_cast<std::size_t>(count));
  MPI_Recv(episodes.data(), count, MPI_LONG_LONG, st.MPI_SOURCE, kTagAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  source = st.MPI_SOURCE;
  return episodes;
}
}  // namespace

void mpi_stop_ranks(const MpiSession& mpi) {
  if (mpi.rank() != 0) return;
  // Each other rank's first request (serve() sends it before anything else), answered with stop.
  for (int left = mpi.size() - 1; left > 0; --left) {
    int source = 0;
    const std::vector<long long> claim = receive_first_request(source);
    if (!claim.empty()) {  // its first batch's rows come first (serve())
      MPI_Status rows;
      MPI_Probe(source, kTagRows, MPI_COMM_WORLD, &rows);
      int n = 0;
      MPI_Get_count(&rows, MPI_DOUBLE, &n);
      std::vector<double> discard(static_cast<std::size_t>(n));
      MPI_Recv(discard.data(), n, MPI_DOUBLE, source, kTagRows, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    const long long stop = -1;
    MPI_Send(&stop, 1, MPI_LONG_LONG, source, kTagWork, MPI_COMM_WORLD);
  }
}

void mpi_run_episodes(const MpiSession& mpi, const CampaignSpec& spec, int dof, int workers, int lanes,
                      const std::vector<long>& all_todo, const std::function<void(std::vector<EpisodeRow>&&)>& done,
                      MpiPrestart* prestart) {
  if (lanes < 1 || lanes > kMaxLanes) throw std::invalid_argument("mpi_run_episodes: lanes out of range");
  if (mpi.rank() != 0) return serve(spec, dof, mpi.rank(), prestart);
  // Each other rank's first request: the episodes it ran while MPI_Init waited (MpiPrestart; none:
  // it waits for work). Those and rank 0's own are not handed out.
  const long count = spec.episode_count();
  std::vector<unsigned char> claimed(static_cast<std::size_t>(count), 0), in_todo(static_cast<std::size_t>(count), 0);
  for (long e : all_todo) in_todo[static_cast<std::size_t>(e)] = 1;
  auto claim = [&](long e, int rank) {
    if (e < 0 || e >= count || !in_todo[static_cast<std::size_t>(e)] || claimed[static_cast<std::size_t>(e)]) {
      std::fprintf(stderr, "mrm-ftc campaign: rank %d ran episode %ld, which was not left to run or another's\n", rank,
                   e);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    claimed[static_cast<std::size_t>(e)] = 1;
  };
  const std::vector<long> own = prestart ? prestart->episodes() : std::vector<long>{};
  for (long e : own) claim(e, 0);
  std::vector<int> waiting;  // ranks that ran nothing yet: answered at once
  for (int left = mpi.size() - 1; left > 0; --left) {
    int source = 0;
    const std::vector<long long> theirs = receive_first_request(source);
    for (long long e : theirs) claim(static_cast<long>(e), source);
    if (theirs.empty()) waiting.push_back(source);
  }
  std::vector<long> todo;
  for (long e : all_todo)
    if (!claimed[static_cast<std::size_t>(e)]) todo.push_back(e);
  // As run_campaign does for threads: batches of the full width over all the workers (rank 0's
  // threads and the other ranks), the last round's split so that they end together
  // (lockstep_batch_at: 24 left after the first batches of 8 on 2 ranks are 8 8 4 4, each rank
  // 8 8 4 in all, the 4 on a narrower instruction set where there is one: lane_width_for), and
  // one episode at a time for what cannot batch; the rows depend on none of it. A batch is named by its first position
  // in todo; rank 0's threads and the other ranks take batches from the same hand-out.
  const long n = static_cast<long>(todo.size()), all_workers = static_cast<long>(mpi.size()) * workers;
  const int width = campaign_batches(spec) ? lanes : 1;
  std::mutex take_m;
  long given = 0;
  bool stopped = false;  // rank 0's threads failed: no more batches
  auto take = [&]() -> long {
    std::lock_guard<std::mutex> lock(take_m);
    if (stopped || given >= n) return -1;
    const long at = given;
    given += lockstep_batch_at(n, at, all_workers, width);
    return at;
  };
  auto batch_of = [&](long at) {
    const int size = lockstep_batch_at(n, at, all_workers, width);
    return std::vector<long>(todo.begin() + at, todo.begin() + at + size);
  };
  std::mutex m;
  auto locked_done = [&](std::vector<EpisodeRow>&& rows) {
    std::lock_guard<std::mutex> lock(m);
    done(std::move(rows));
  };
  std::exception_ptr local_error;
  std::thread local([&] {
    try {
      if (!own.empty())
        for (auto& rows : prestart->rows()) locked_done(std::move(rows));
      parallel_for(workers, take, [&](long at) {
        const std::vector<long> episodes = batch_of(at);
        if (episodes.size() == 1) {
          locked_done(run_episode(spec, episodes[0]));
        } else {
          for (auto& rows : run_episode_batch(spec, episodes, static_cast<int>(episodes.size())))
            locked_done(std::move(rows));
        }
      });
    } catch (...) {
      local_error = std::current_exception();
      std::lock_guard<std::mutex> lock(take_m);
      stopped = true;
    }
  });
  const std::size_t one = message_size(spec, dof);
  std::vector<double> buf(one * static_cast<std::size_t>(std::max(1, width)));
  std::vector<long long> work;
  int active = mpi.size() - 1;
  auto answer = [&](int rank) {  // the next batch, or stop
    work.clear();
    if (const long at = take(); at >= 0)
      for (long e : batch_of(at)) work.push_back(e);
    else
      work.push_back(-1);
    MPI_Send(work.data(), static_cast<int>(work.size()), MPI_LONG_LONG, rank, kTagWork, MPI_COMM_WORLD);
    if (work[0] < 0) --active;
  };
  for (int rank : waiting) answer(rank);
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(kPollInterval);
      continue;
    }
    if (st.MPI_TAG == kTagRows) {
      int size = 0;  // a rank's first batch (MpiPrestart) may be wider than rank 0's
      MPI_Get_count(&st, MPI_DOUBLE, &size);
      if (static_cast<std::size_t>(size) > buf.size()) buf.resize(static_cast<std::size_t>(size));
      MPI_Status got;
      MPI_Recv(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, st.MPI_SOURCE, kTagRows, MPI_COMM_WORLD, &got);
      int n = 0;
      MPI_Get_count(&got, MPI_DOUBLE, &n);
      if (n <= 0 || static_cast<std::size_t>(n) % one != 0)
        throw std::runtime_error("campaign (MPI): a malformed batch from another rank");
      for (std::size_t at = 0; at < static_cast<std::size_t>(n); at += one)
        locked_done(unpack(buf.data() + at, spec.controllers.size(), dof));
    } else {
      std::fprintf(stderr, "mrm-ftc campaign: an unexpected message (tag %d) from rank %d\n", st.MPI_TAG,
                   st.MPI_SOURCE);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    answer(st.MPI_SOURCE);
  }
  local.join();
  if (local_error) std::rethrow_exception(local_error);
}

}  // namespace mrm::app
