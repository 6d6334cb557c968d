#include "core/envs/mushroom.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::core::envs {
namespace {

constexpr int kFields = kMushroomAttributes + 1;

[[noreturn]] void Fail(int line, const std::string& reason) {
  throw std::invalid_argument("mushroom data, line " + std::to_string(line) + ": " + reason);
}

std::string Printable(char c) {
  if (c >= 0x21 && c <= 0x7e) return std::string("'") + c + "'";
  return "byte " + std::to_string(static_cast<unsigned char>(c));
}

// The token for a message: printable ASCII as is, other bytes as \xNN, at most 16 bytes.
std::string Quoted(std::string_view token) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (std::size_t i = 0; i < token.size() && i < 16; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c <= 0x7e) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > 16) out += "...";
  return out + "\"";
}

// One record as its 23 single-character fields (class first).
using Record = std::array<char, kFields>;

Record SplitRecord(std::string_view line, int line_number) {
  Record record{};
  int field = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view token = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (field >= kFields) {
      Fail(line_number, "more than " + std::to_string(kFields) + " comma-separated fields");
    }
    if (token.empty() && comma == std::string_view::npos) {
      Fail(line_number, "line ends after field " + std::to_string(field) + "; truncated?");
    }
    if (token.size() != 1) {
      Fail(line_number, "field " + std::to_string(field + 1) + " is " + Quoted(token) +
                            ", expected exactly one character");
    }
    // Visible ASCII only: anything else means a binary or mis-encoded file.
    if (token[0] < 0x21 || token[0] > 0x7e) {
      Fail(line_number,
           "field " + std::to_string(field + 1) + " is " + Printable(token[0]) + ", not printable");
    }
    record[field++] = token[0];
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (field != kFields) {
    Fail(line_number, "has " + std::to_string(field) + " fields, expected " +
                          std::to_string(kFields) + " (class + 22 attributes); truncated?");
  }
  if (record[0] != 'e' && record[0] != 'p') {
    Fail(line_number, "class is " + Printable(record[0]) + ", expected 'e' or 'p'");
  }
  return record;
}

}  // namespace

MushroomData ParseMushroom(std::string_view text) {
  std::vector<Record> records;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    records.push_back(SplitRecord(line, line_number));
  }
  if (records.empty()) {
    throw std::invalid_argument("mushroom data: no records (empty input)");
  }

  // Column offsets of each attribute's one-hot block: the values that occur, in character order
  // (as pandas.get_dummies orders them).
  std::array<std::array<int, 128>, kMushroomAttributes> column{};
  int dims = 0;
  for (int a = 0; a < kMushroomAttributes; ++a) {
    std::array<bool, 128> seen{};
    for (const Record& r : records) seen[static_cast<unsigned char>(r[a + 1])] = true;
    for (int c = 0; c < 128; ++c) column[a][c] = seen[c] ? dims++ : -1;
  }

  MushroomData data;
  data.contexts = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(records.size()), dims);
  data.edible.resize(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    data.edible[i] = records[i][0] == 'e';
    for (int a = 0; a < kMushroomAttributes; ++a) {
      data.contexts(static_cast<Eigen::Index>(i),
                    column[a][static_cast<unsigned char>(records[i][a + 1])]) = 1.0f;
    }
  }
  return data;
}

MushroomBandit::MushroomBandit(const MushroomData& data, const MushroomRewards& rewards)
    : data_(&data), rewards_(rewards) {
  if (data.Rows() == 0) throw std::invalid_argument("MushroomBandit: data has no rows");
  if (static_cast<std::size_t>(data.Rows()) != data.edible.size()) {
    throw std::invalid_argument("MushroomBandit: contexts and labels differ in length");
  }
  if (!std::isfinite(rewards.eat_stddev) || rewards.eat_stddev < 0.0) {
    throw std::invalid_argument("MushroomBandit: eat_stddev must be finite and >= 0");
  }
}

int MushroomBandit::SampleContext(math::Rng& rng) const {
  std::uniform_int_distribution<int> pick(0, Rows() - 1);
  return pick(rng);
}

double MushroomBandit::ExpectedReward(int index, int action) const {
  if (action == kNoEat) return rewards_.no_eat_reward;
  return data_->edible[index] ? rewards_.eat_edible_mean : rewards_.eat_poisonous_mean;
}

double MushroomBandit::SampleReward(int index, int action, math::Rng& rng) const {
  if (action == kNoEat) return rewards_.no_eat_reward;
  std::normal_distribution<double> noise(0.0, 1.0);
  return ExpectedReward(index, action) + rewards_.eat_stddev * noise(rng);
}

}  // namespace swarm::core::envs
