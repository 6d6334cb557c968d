#include "idl/files/config_loader.hpp"

#include <fstream>
#include <sstream>
#include <utility>

namespace swarm::runfiles {

ConfigError::ConfigError(std::string file, std::string field, std::string message)
    : std::runtime_error(field.empty() ? file + ": " + message
                                       : file + ": " + field + ": " + message),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

core::config::RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& file) {
  core::config::RunConfig config = ReadRunConfig(yaml_text, file);
  const core::config::ConfigIssues issues = core::config::Validate(config);
  if (!issues.empty()) throw ConfigError(file, issues.front().field, issues.front().message);
  return config;
}

core::config::RunConfig LoadRunConfig(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path.string(), "", "cannot read file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path.string(), "", "cannot read file");
  return ParseRunConfig(text.str(), path.string());
}

}  // namespace swarm::runfiles
