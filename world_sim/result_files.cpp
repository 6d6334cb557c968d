#include "world_sim/result_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "idl/files/file_write.hpp"

namespace swarm::world_sim {

namespace fs = std::filesystem;
using runfiles::WriteError;

namespace {

// Bytes up to and including the last '\n' of the open file `fd` of `size` bytes (0: none),
// read backwards in blocks: a large trajectories.csv is not read whole.
std::uint64_t EndOfLastRow(int fd, std::uint64_t size, const fs::path& path) {
  char block[4096];
  std::uint64_t end = size;
  while (end > 0) {
    const std::uint64_t start = end > sizeof block ? end - sizeof block : 0;
    const std::size_t length = static_cast<std::size_t>(end - start);
    if (pread(fd, block, length, static_cast<off_t>(start)) != static_cast<ssize_t>(length)) {
      throw std::runtime_error("cannot read " + path.string() + ": " + std::strerror(errno));
    }
    for (std::size_t i = length; i > 0; --i) {
      if (block[i - 1] == '\n') return start + i;
    }
    end = start;
  }
  return 0;
}

// Truncates `fd` to `size` and puts the write position there; 0 or the errno.
int Cut(int fd, std::uint64_t size) {
  if (ftruncate(fd, static_cast<off_t>(size)) != 0) return errno;
  if (lseek(fd, static_cast<off_t>(size), SEEK_SET) < 0) return errno;
  return 0;
}

}  // namespace

CsvAppender::CsvAppender(const fs::path& path, std::string_view header, bool append) : path_(path) {
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw WriteError(path, errno);
  try {
    struct stat st {};
    if (fstat(fd_, &st) != 0) throw WriteError(path, errno);
    // Writes go at size_: the end of the last whole row (a partial one cut off), or 0.
    size_ = append ? EndOfLastRow(fd_, static_cast<std::uint64_t>(st.st_size), path) : 0;
    if (const int error = Cut(fd_, size_); error != 0) throw WriteError(path, error);
    if (size_ == 0) {
      std::string line(header);
      line += '\n';
      Append(line);
    }
  } catch (...) {
    close(fd_);
    throw;
  }
}

CsvAppender::~CsvAppender() { close(fd_); }

void CsvAppender::Append(std::string_view rows) {
  const int error = runfiles::WriteAll(fd_, rows.data(), rows.size());
  if (error == 0) {
    size_ += rows.size();
    return;
  }
  // Part of the block may have reached the file: cut it off, so no partial row stays.
  if (const int cut_error = Cut(fd_, size_); cut_error != 0) {
    throw WriteError(WriteError(path_, error).what() +
                     std::string("; cutting off the partial row failed too: ") +
                     std::strerror(cut_error));
  }
  throw WriteError(path_, error);
}

void CsvAppender::CutTo(std::uint64_t size) {
  if (size > size_) throw std::invalid_argument("CsvAppender::CutTo: past the end of the file");
  if (size == size_) return;
  if (const int error = Cut(fd_, size); error != 0) throw WriteError(path_, error);
  size_ = size;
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

// Keeps the header and the rows before the first one of an episode >= first_episode or a
// partial last row (std::getline sets eof when a line has no '\n'); a missing file stays
// missing.
void TruncateCsv(const fs::path& path, int first_episode) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  std::string line;
  std::uint64_t keep = 0;
  bool header = true;
  while (std::getline(in, line) && !in.eof()) {
    if (!header && !line.empty() && EpisodeOf(line, path) >= first_episode) break;
    keep += line.size() + 1;
    header = false;
  }
  in.close();
  if (keep == fs::file_size(path)) return;
  if (truncate(path.c_str(), static_cast<off_t>(keep)) != 0) throw WriteError(path, errno);
}

}  // namespace

int NextEpisodeOnDisk(const fs::path& run_dir, int first_episode) {
  const fs::path path = run_dir / "episodes.csv";
  std::ifstream in(path, std::ios::binary);
  if (!in) return first_episode;
  std::string line;
  std::getline(in, line);  // header
  int next = first_episode;
  while (std::getline(in, line) && !in.eof()) {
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
