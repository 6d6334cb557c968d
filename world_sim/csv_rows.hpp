#pragma once
/// Reading back the run-folder CSV files that RunRecorder writes (episodes.csv,
/// trajectories.csv, decisions.csv): comma-separated, no quoting, one exact header line.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::world_sim {

/// The cells of one CSV line split at commas; a trailing comma gives a last, empty cell.
std::vector<std::string> SplitCsvLine(const std::string& line);

/// Streams `path`, whose first line must be exactly `header`, handing each non-empty data row to
/// `row(cells, line_number)` (line numbers from 2); `row` returns false to stop early. Throws
/// std::runtime_error naming the file for a file that cannot be read or another header.
template <typename RowFn>
void ForEachCsvRow(const std::filesystem::path& path, std::string_view header, RowFn row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::string line;
  if (!std::getline(in, line) || line != header) {
    throw std::runtime_error(path.string() + ": header is not '" + std::string(header) + "'");
  }
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    if (!row(SplitCsvLine(line), number)) return;
  }
}

}  // namespace swarm::world_sim
