#include "folder_recorder.hpp"

#include <demir/core/error.hpp>
#include <demir/sim/output_folder.hpp>

#include <cstdio>

namespace demir::sim {

FolderRecorder::FolderRecorder(const std::filesystem::path& dir, bool overwrite) : dir_(dir) {
  claim_output_folder(dir, overwrite);
  events_.open(dir / "events.jsonl");
  trajectories_.open(dir / "trajectories.csv");
  if (!events_ || !trajectories_) throw InputError("cannot write to output folder '" + dir.string() + "'");
  trajectories_ << "t,robot,x,y,heading\n";
}

void FolderRecorder::event(const agent::Event&, std::string_view line) { events_ << line << '\n'; }

void FolderRecorder::pose(double t, const std::string& robot, const Pose2& pose) {
  char row[160];
  std::snprintf(row, sizeof row, "%.6f,%s,%.6f,%.6f,%.6f\n", t, robot.c_str(), pose.position.x(), pose.position.y(),
                pose.heading);
  trajectories_ << row;
}

void FolderRecorder::finish(const std::string& summary) {
  events_.flush();
  trajectories_.flush();
  std::ofstream f(dir_ / "summary.json");
  f << summary;
}

}  // namespace demir::sim
