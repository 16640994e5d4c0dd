// The parts of an MPI campaign's fixed and per-message costs (docs/performance.md, "MPI at
// scale"), each rank timing its own: MPI_Init_thread, loading the campaign file, the pre-check as
// every rank did it before issue 23 (all episodes) and as now (its share, then the MPI_Allreduce
// that agrees on the answer), the round trip of one episode's rows to rank 0 and the next index
// back through a polling loop like the campaign's (Iprobe, else sleep 200 us), and MPI_Finalize.
// Rank 0 prints every rank's line. Not a copy of the command's flow: its parts, timed apart.
// Usage: mpirun -n R mpi_costs CAMPAIGN.yaml [--messages M]   (M round trips per other rank)
#include <fmt/core.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "mrm/campaign/campaign.hpp"
#include "mrm/simulation/episode_metrics.hpp"

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
constexpr int kTagRows = 2, kTagWork = 3;
constexpr auto kPollInterval = std::chrono::microseconds(200);  // app/commands/campaign_mpi.cpp's
}  // namespace

int main(int argc, char** argv) {
  const auto t_init = Clock::now();
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  const double init = since(t_init);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (argc < 2) {
    if (rank == 0) fmt::print(stderr, "usage: mpirun -n R mpi_costs CAMPAIGN.yaml [--messages M]\n");
    MPI_Finalize();
    return 64;
  }
  const int messages = argc >= 4 && std::string(argv[2]) == "--messages" ? std::atoi(argv[3]) : 200;

  auto t = Clock::now();
  const mrm::CampaignSpec spec = mrm::load_campaign_file(argv[1]);
  const double load = since(t);
  t = Clock::now();
  const int dof = mrm::check_campaign_share(spec, 1, 1, 0).dof;
  const double check_all = since(t);
  t = Clock::now();
  long first_bad = mrm::check_campaign_share(spec, 1, size, rank).first_bad;
  const double check_share = since(t);
  t = Clock::now();
  MPI_Allreduce(MPI_IN_PLACE, &first_bad, 1, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
  const double allreduce = since(t);

  // One episode's message: [episode, per controller: index, packed metrics] (campaign_mpi.cpp).
  const std::size_t width = 1 + spec.controllers.size() * (1 + mrm::packed_metric_size(dof));
  std::vector<double> rows(width, 1.0);
  double trip_median = 0.0, trip_p90 = 0.0, serve_cpu = 0.0;
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0) {
    // The server: as the campaign's, it polls and sleeps when nothing is there.
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    long left = static_cast<long>(size - 1) * messages, served = 0;
    while (left > 0) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagRows, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        std::this_thread::sleep_for(kPollInterval);
        continue;
      }
      MPI_Recv(rows.data(), static_cast<int>(width), MPI_DOUBLE, st.MPI_SOURCE, kTagRows, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      const long long next = served++;
      MPI_Send(&next, 1, MPI_LONG_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
      --left;
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    serve_cpu = served > 0 ? ((c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec)) / served : 0.0;
  } else {
    std::vector<double> trips;
    for (int m = 0; m < messages; ++m) {
      const auto s = Clock::now();
      MPI_Send(rows.data(), static_cast<int>(width), MPI_DOUBLE, 0, kTagRows, MPI_COMM_WORLD);
      long long next = 0;
      MPI_Recv(&next, 1, MPI_LONG_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      trips.push_back(since(s));
    }
    std::sort(trips.begin(), trips.end());
    trip_median = trips[trips.size() / 2];
    trip_p90 = trips[trips.size() * 9 / 10];
  }

  const double mine[] = {init, load, check_all, check_share, allreduce, trip_median, trip_p90, serve_cpu};
  constexpr int kN = sizeof(mine) / sizeof(mine[0]);
  std::vector<double> all(static_cast<std::size_t>(kN * size));
  MPI_Gather(mine, kN, MPI_DOUBLE, all.data(), kN, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  // MPI_Finalize's own time is printed by each rank after it (stderr is not gathered).
  if (rank == 0) {
    fmt::print("mpi_costs: {} ({} episodes x {} controllers), {} ranks, {} messages of {} doubles per other rank\n",
               argv[1], spec.episode_count(), spec.controllers.size(), size, messages, width);
    for (int r = 0; r < size; ++r) {
      const double* v = all.data() + static_cast<std::ptrdiff_t>(r) * kN;
      fmt::print(
          "rank {}: MPI_Init {:.3f} s, load {:.1f} ms, pre-check of all {:.1f} ms, of its share {:.1f} ms + "
          "allreduce {:.2f} ms",
          r, v[0], 1e3 * v[1], 1e3 * v[2], 1e3 * v[3], 1e3 * v[4]);
      if (r == 0)
        fmt::print(", serving {:.1f} us CPU a message\n", 1e6 * v[7]);
      else
        fmt::print(", round trip median {:.0f} us, 90 % {:.0f} us\n", 1e6 * v[5], 1e6 * v[6]);
    }
    std::fflush(stdout);
  }
  t = Clock::now();
  MPI_Finalize();
  const double finalize = since(t);
  if (rank == 0) fmt::print("rank 0: MPI_Finalize {:.3f} s\n", finalize);
  return 0;
}
