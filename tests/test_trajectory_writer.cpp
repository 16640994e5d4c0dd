// CsvTrajectoryWriter formats its rows on a formatter thread, a block of kRowsPerBlock rows at
// a time: the file must hold exactly the rows the loop produced, in order, in shortest
// round-trip form, whatever the number of rows relative to the block size.
#include <gtest/gtest.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mrm/io/scenario_file.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"
#include "temp_dir.hpp"

using namespace mrm;

namespace {

// The reference: the time and the joint's q and dq of each row, formatted in the loop.
class RecordingSink final : public TrajectorySink {
 public:
  void begin(const Simulator&) override {}
  void row(const Simulator& sim) override {
    std::string line = text(sim.time());
    for (int i = 0; i < sim.dof(); ++i) line += "," + text(sim.state().q[i]) + "," + text(sim.state().dq[i]);
    lines.push_back(line);
  }
  void end(const Simulator&) override {}
  std::vector<std::string> lines;

 private:
  static std::string text(double v) {
    char tmp[32];
    return std::string(tmp, std::to_chars(tmp, tmp + sizeof tmp, v).ptr);
  }
};

// Both sinks on one run: the writer's rows reduced to t, q1, dq1, q2, dq2, ... (columns 0, then
// 1 and 2 of each joint's group).
void both(Simulator& sim, CsvTrajectoryWriter& writer, RecordingSink& rec) {
  struct Tee final : TrajectorySink {
    TrajectorySink *a, *b;
    void begin(const Simulator& s) override { a->begin(s), b->begin(s); }
    void row(const Simulator& s) override { a->row(s), b->row(s); }
    void end(const Simulator& s) override { a->end(s), b->end(s); }
  } tee;
  tee.a = &writer;
  tee.b = &rec;
  const RunSummary summary = sim.run(&tee);
  ASSERT_FALSE(summary.diverged);
}

// The open-loop fixture, one trajectory row every `every` periods, `periods` control periods
// long (< 0: the file's duration).
std::unique_ptr<Simulator> open_loop_simulator(int every, long periods) {
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  sc.output.every = every;
  if (periods >= 0) sc.simulation.duration = static_cast<double>(periods) * sc.simulation.control_period;
  return make_simulator(sc);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST(TrajectoryWriter, WritesEveryRowInOrderAcrossBlocks) {
  test_support::TempDir dir("mrm_writer");
  const std::size_t block = CsvTrajectoryWriter::kRowsPerBlock;
  // Row counts below, at and around one and several blocks.
  for (const auto formatting :
       {CsvTrajectoryWriter::Formatting::background, CsvTrajectoryWriter::Formatting::in_loop}) {
    for (const std::size_t rows : {std::size_t{1}, block - 1, block, block + 1, 3 * block + 7}) {
      const std::unique_ptr<Simulator> owned = open_loop_simulator(1, static_cast<long>(rows) - 1);
      Simulator& sim = *owned;
      const std::string path = (dir.path() / ("t" + std::to_string(rows) + ".csv")).string();
      RecordingSink rec;
      {
        CsvTrajectoryWriter writer(path, formatting);
        both(sim, writer, rec);
        EXPECT_TRUE(writer.ok());
      }
      ASSERT_EQ(rec.lines.size(), rows);
      std::ifstream in(path);
      std::string header, line;
      std::getline(in, header);
      const std::vector<std::string> names = split(header);
      const int n = sim.dof();
      const std::size_t group = (names.size() - 1) / static_cast<std::size_t>(n);
      std::size_t count = 0;
      while (std::getline(in, line)) {
        const std::vector<std::string> cells = split(line);
        ASSERT_EQ(cells.size(), names.size()) << "row " << count;
        std::string reduced = cells[0];
        for (int i = 0; i < n; ++i) reduced += "," + cells[1 + i * group] + "," + cells[2 + i * group];
        ASSERT_LT(count, rows);
        EXPECT_EQ(reduced, rec.lines[count]) << "row " << count << " of " << rows << ", in loop "
                                             << (formatting == CsvTrajectoryWriter::Formatting::in_loop);
        ++count;
      }
      EXPECT_EQ(count, rows);
    }
  }
}

namespace {
// Threads of this process (entries of /proc/self/task).
int thread_count() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task")) ++n;
  return n;
}
}  // namespace

TEST(TrajectoryWriter, DestroyedWithoutEndStopsItsFormatter) {
  // A run abandoned by an exception destroys the writer without end(): the destructor returns
  // (no hang) and the formatter thread is gone (joined, not left running or detached).
  test_support::TempDir dir("mrm_writer");
  const std::unique_ptr<Simulator> owned = open_loop_simulator(1, -1);
  Simulator& sim = *owned;
  // A first thread, joined: ThreadSanitizer's runtime starts its own background thread with the
  // process's first thread, and it must be counted in `before`.
  std::thread([] {}).join();
  const int before = thread_count();
  auto writer = std::make_unique<CsvTrajectoryWriter>((dir.path() / "x.csv").string());
  writer->begin(sim);
  for (std::size_t r = 0; r < 2 * CsvTrajectoryWriter::kRowsPerBlock + 3; ++r) writer->row(sim);
  ASSERT_EQ(thread_count(), before + 1) << "the formatter thread should be running";
  std::promise<void> destroyed;
  std::future<void> done = destroyed.get_future();
  std::thread destroyer([&] {
    writer.reset();
    destroyed.set_value();
  });
  if (done.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    ADD_FAILURE() << "the destructor did not return within 20 s";
    std::fflush(nullptr);
    std::_Exit(1);  // the destroyer thread still uses this frame: end here
  }
  destroyer.join();
  EXPECT_EQ(thread_count(), before);
}

TEST(TrajectoryWriter, BothFormattingsWriteTheSameBytes) {
  test_support::TempDir dir("mrm_writer");
  std::string text[2];
  int k = 0;
  for (const auto formatting :
       {CsvTrajectoryWriter::Formatting::background, CsvTrajectoryWriter::Formatting::in_loop}) {
    const std::unique_ptr<Simulator> sim = open_loop_simulator(1, -1);
    const std::string path = (dir.path() / ("f" + std::to_string(k) + ".csv")).string();
    {
      CsvTrajectoryWriter writer(path, formatting);
      ASSERT_FALSE(sim->run(&writer).diverged);
      EXPECT_TRUE(writer.ok());
    }
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    text[k++] = ss.str();
  }
  EXPECT_GT(text[0].size(), 1000u);
  EXPECT_EQ(text[0], text[1]);
}
