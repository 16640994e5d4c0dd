#include "run_scenario.hpp"

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "mrm/io/scenario_file.hpp"
#include "mrm/output.hpp"
#include "mrm/run.hpp"

namespace mrm::app {

PreparedRun prepare_run(const std::string& scenario_path, const std::string& controller_override) {
  return PreparedRun{make_simulator(load_scenario_file(scenario_path), controller_override)};
}

RunSummary write_run(PreparedRun& run, OutputTransaction& out, const std::string& prefix) {
  const std::string trajectory = prefix + "trajectory.csv";
  RunSummary summary;
  {
    const std::string path = out.temp_path(trajectory);
    std::unique_ptr<CsvTrajectoryWriter> writer;
    try {
      writer = std::make_unique<CsvTrajectoryWriter>(path);
    } catch (const std::runtime_error&) {
      throw std::runtime_error("cannot write " + out.dir() + "/" + trajectory + ": " + std::strerror(errno));
    }
    summary = run.sim->run(writer.get());
    if (!writer->ok()) throw std::runtime_error("could not write " + out.dir() + "/" + trajectory);
  }
  out.write_text(prefix + "summary.json", summary_json_text(summary, *run.sim));
  return summary;
}

RunSummary execute_run(PreparedRun& run, const std::string& out_dir) {
  OutputTransaction out(out_dir);
  const RunSummary summary = write_run(run, out);
  out.commit();
  return summary;
}

}  // namespace mrm::app
