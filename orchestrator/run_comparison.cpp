#include "orchestrator/run_comparison.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "orchestrator/run_summary.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

// How a column's value reads in text and md.
enum class Cell { kName, kCount, kPercent, kSeconds, kMetres };

struct Column {
  const char* header;  // text and md
  const char* key;     // csv and json; for the metrics, metrics.json's key
  Cell cell;
};

// The one list of columns (the file comment of run_comparison.hpp).
constexpr Column kColumns[] = {
    {"run", "run", Cell::kName},
    {"policy", "policy", Cell::kName},
    {"episodes", "episodes", Cell::kCount},
    {"success", "success_rate", Cell::kPercent},
    {"collision", "collision_rate", Cell::kPercent},
    {"timeout", "timeout_rate", Cell::kPercent},
    {"time to goal", "mean_time_to_goal_s", Cell::kSeconds},
    {"formation err.", "mean_formation_error_m", Cell::kMetres},
    {"min clearance", "min_separation_m", Cell::kMetres},
};

// A run's value in `column`: a string, a number, or null where metrics.json has none.
nlohmann::json Value(const ComparedRun& run, const Column& column) {
  const std::string key = column.key;
  if (key == "run") return run.label;
  const nlohmann::json& m = run.metrics;
  if (key == "policy") {
    if (m.contains("provenance") && m["provenance"].contains("policy")) {
      return m["provenance"]["policy"];
    }
    return m.value("policy", std::string("?"));
  }
  return m.at(key);
}

std::string Printf(const char* format, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

std::string Text(const nlohmann::json& v, Cell cell) {
  if (v.is_null()) return "-";
  switch (cell) {
    case Cell::kName:
      return v.get<std::string>();
    case Cell::kCount:
      return std::to_string(v.get<long long>());
    case Cell::kPercent:
      return Printf("%.1f%%", 100.0 * v.get<double>());
    case Cell::kSeconds:
      return Printf("%.1fs", v.get<double>());
    case Cell::kMetres:
      return Printf("%.3fm", v.get<double>());
  }
  return "?";
}

// A CSV field: numbers in nlohmann's shortest round-trip form; text quoted when it must be.
std::string Csv(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (!v.is_string()) return v.dump();
  const std::string s = v.get<std::string>();
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

using Cells = std::vector<std::vector<std::string>>;  // [row][column], row 0 the header

Cells TextCells(const std::vector<ComparedRun>& runs) {
  Cells cells(1);
  for (const Column& c : kColumns) cells[0].emplace_back(c.header);
  for (const ComparedRun& run : runs) {
    std::vector<std::string>& row = cells.emplace_back();
    for (const Column& c : kColumns) row.push_back(Text(Value(run, c), c.cell));
  }
  return cells;
}

std::string AlignedText(const Cells& cells) {
  std::vector<std::size_t> width(std::size(kColumns), 0);
  for (const auto& row : cells) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::ostringstream out;
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string pad(width[i] - row[i].size(), ' ');
      if (i > 0) line += "  ";
      line += kColumns[i].cell == Cell::kName ? row[i] + pad : pad + row[i];
    }
    line.erase(line.find_last_not_of(' ') + 1);
    out << line << "\n";
  }
  return out.str();
}

std::string Markdown(const Cells& cells) {
  std::ostringstream out;
  for (std::size_t r = 0; r < cells.size(); ++r) {
    out << "|";
    for (const std::string& cell : cells[r]) out << " " << cell << " |";
    out << "\n";
    if (r == 0) {
      out << "|";
      for (const Column& c : kColumns) out << (c.cell == Cell::kName ? "---|" : "---:|");
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace

std::optional<TableFormat> TableFormatFromName(std::string_view name) {
  constexpr TableFormat kFormats[] = {TableFormat::kText, TableFormat::kMarkdown, TableFormat::kCsv,
                                      TableFormat::kJson};
  for (std::size_t i = 0; i < std::size(kFormats); ++i) {
    if (name == kTableFormatNames[i]) return kFormats[i];
  }
  return std::nullopt;
}

std::vector<ComparedRun> ReadComparedRuns(const std::vector<fs::path>& run_dirs) {
  std::vector<ComparedRun> runs;
  for (const fs::path& dir : run_dirs) {
    std::string label = dir.string();
    while (label.size() > 1 && label.back() == '/') label.pop_back();
    runs.push_back({label, ReadFinishedRunMetrics(dir)});
  }
  return runs;
}

std::string FormatRunComparison(const std::vector<ComparedRun>& runs, TableFormat format) {
  switch (format) {
    case TableFormat::kText:
      return AlignedText(TextCells(runs));
    case TableFormat::kMarkdown:
      return Markdown(TextCells(runs));
    case TableFormat::kCsv: {
      std::string out;
      for (std::size_t i = 0; i < std::size(kColumns); ++i) {
        if (i > 0) out += ',';
        out += kColumns[i].key;
      }
      out += '\n';
      for (const ComparedRun& run : runs) {
        for (std::size_t i = 0; i < std::size(kColumns); ++i) {
          if (i > 0) out += ',';
          out += Csv(Value(run, kColumns[i]));
        }
        out += '\n';
      }
      return out;
    }
    case TableFormat::kJson: {
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (const ComparedRun& run : runs) {
        nlohmann::ordered_json row = nlohmann::ordered_json::object();
        for (const Column& c : kColumns) row[c.key] = Value(run, c);
        rows.push_back(row);
      }
      return rows.dump(2) + "\n";
    }
  }
  return {};
}

}  // namespace swarm::orchestrator
