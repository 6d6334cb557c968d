#include "bench/bnl_bench/rollout_input.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "bench/bnl_bench/bandit_command.hpp"

namespace swarm::bench {
namespace {

namespace fs = std::filesystem;

std::string_view Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// The whole of `text` as a number of type T (from_chars: no sign '+', no spaces), or nullopt.
template <typename T>
std::optional<T> ParseWhole(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string Join(const std::vector<std::string>& fields) {
  std::string out;
  for (const std::string& f : fields) out += (out.empty() ? "" : ",") + f;
  return out;
}

// A line as quoted in a message: itself if it is printable ASCII, else its length.
std::string Quoted(const std::string& line) {
  const bool text =
      std::all_of(line.begin(), line.end(), [](char c) { return c >= ' ' && c <= '~'; });
  return text ? "'" + line + "'" : std::to_string(line.size()) + " bytes of binary data";
}

std::string At(const std::string& path, int row) {
  return "actions file '" + path + "' line " + std::to_string(row + 2) + ": ";
}

}  // namespace

std::vector<double> ParseStateList(std::string_view text, const std::vector<std::string>& fields,
                                   std::string_view env) {
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = Trim(text.substr(start, comma - start));
    const std::optional<double> v = ParseWhole<double>(item);
    const std::string which =
        "--state value " + std::to_string(values.size() + 1) + " '" + std::string(item) + "' ";
    if (!v) throw UsageError(which + "is not a number");
    if (!std::isfinite(*v)) throw UsageError(which + "is not finite");
    values.push_back(*v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (values.size() != fields.size()) {
    throw UsageError("--state: " + std::string(env) + " needs " + std::to_string(fields.size()) +
                     " values (" + Join(fields) + "), got " + std::to_string(values.size()));
  }
  return values;
}

std::vector<std::string> ReadActionColumn(const std::string& path) {
  const std::string file = "actions file '" + path + "'";
  if (fs::is_directory(path)) throw UsageError(file + " is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(file + " cannot be read");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  if (text.empty()) throw UsageError(file + " is empty");

  std::istringstream lines(text);
  std::string line;
  std::vector<std::string> actions;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = file + " line " + std::to_string(number) + ": ";
    if (number == 1) {
      if (line != "index,action") {
        throw UsageError(where + "expected the header 'index,action', got " + Quoted(line));
      }
      continue;
    }
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos) {
      throw UsageError(where + "expected 'index,action', got " + Quoted(line));
    }
    const int row = number - 2;
    const std::string_view index = Trim(std::string_view(line).substr(0, comma));
    if (ParseWhole<long long>(index) != row) {
      throw UsageError(where + "index '" + std::string(index) + "' should be " +
                       std::to_string(row));
    }
    actions.emplace_back(Trim(std::string_view(line).substr(comma + 1)));
  }
  if (actions.empty()) throw UsageError(file + " has a header but no actions");
  return actions;
}

int ParseDiscreteAction(std::string_view text, int num_actions, const std::string& path, int row) {
  const std::optional<long long> a = ParseWhole<long long>(text);
  if (!a || *a < 0 || *a >= num_actions) {
    throw UsageError(At(path, row) + "action '" + std::string(text) +
                     "' is not an integer in [0, " + std::to_string(num_actions) + ")");
  }
  return static_cast<int>(*a);
}

double ParseContinuousAction(std::string_view text, const std::string& path, int row) {
  const std::optional<double> a = ParseWhole<double>(text);
  if (!a || !std::isfinite(*a)) {
    throw UsageError(At(path, row) + "action '" + std::string(text) + "' is not a finite number");
  }
  return *a;
}

}  // namespace swarm::bench
