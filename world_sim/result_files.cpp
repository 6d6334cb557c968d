#include "world_sim/result_files.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::world_sim {

namespace fs = std::filesystem;

CsvAppender::CsvAppender(const fs::path& path, std::string_view header, bool append)
    : path_(path) {
  const bool extend = append && fs::exists(path) && fs::file_size(path) > 0;
  out_.open(path, std::ios::binary | (extend ? std::ios::app : std::ios::trunc));
  if (!out_) throw std::runtime_error("cannot open " + path.string() + " for writing");
  if (!extend) {
    out_ << header << '\n';
    out_.flush();
  }
  if (!out_) throw std::runtime_error("cannot write " + path.string());
}

void CsvAppender::Append(std::string_view rows) {
  out_.write(rows.data(), static_cast<std::streamsize>(rows.size()));
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
}

namespace {

// The episode number of a data row (its first field).
int EpisodeOf(const std::string& line, const fs::path& path) {
  try {
    return std::stoi(line.substr(0, line.find(',')));
  } catch (const std::exception&) {
    throw std::runtime_error(path.string() + ": malformed row '" + line + "'");
  }
}

// Keeps the header and the rows whose episode is < first_episode; a missing file stays missing.
void TruncateCsv(const fs::path& path, int first_episode) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  std::string line;
  std::string kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (header || EpisodeOf(line, path) < first_episode) kept += line + '\n';
    header = false;
  }
  in.close();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << kept;
  if (!out) throw std::runtime_error("cannot rewrite " + path.string());
}

}  // namespace

int NextEpisodeOnDisk(const fs::path& run_dir, int first_episode) {
  const fs::path path = run_dir / "episodes.csv";
  std::ifstream in(path, std::ios::binary);
  if (!in) return first_episode;
  std::string line;
  std::getline(in, line);  // header
  int next = first_episode;
  while (std::getline(in, line)) {
    if (!line.empty()) next = std::max(next, EpisodeOf(line, path) + 1);
  }
  return next;
}

void TruncateResults(const fs::path& run_dir, int first_episode) {
  TruncateCsv(run_dir / "episodes.csv", first_episode);
  TruncateCsv(run_dir / "trajectories.csv", first_episode);
  TruncateCsv(run_dir / "decisions.csv", first_episode);
  TruncateCsv(run_dir / "logs" / "episode_times.csv", first_episode);
}

}  // namespace swarm::world_sim
