#pragma once
/// Loads a run config from YAML (yaml-cpp) strictly: every key must be known, every value of the
/// right type, and the result must pass core::config::Validate. Missing keys take the in-class
/// defaults except the required ones: `scenario`, `scenario.formations` and each formation's
/// `robots`. The YAML keys are the struct member names of core/config/*.hpp. Reading and dumping
/// walk the one schema of core/config/run_schema.hpp (docs/config.md lists every key), so a
/// field cannot be read but not written, or the other way round.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/config/run_config.hpp"

namespace swarm::runfiles {

/// A config that cannot be used. what() reads "FILE: FIELD: MESSAGE" (FIELD empty for problems of
/// the file itself, e.g. unreadable or invalid YAML: then "FILE: MESSAGE").
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string field, std::string message);
  const std::string& File() const { return file_; }
  const std::string& Field() const { return field_; }
  const std::string& Message() const { return message_; }

 private:
  std::string file_;
  std::string field_;
  std::string message_;
};

/// Reads, parses and validates `path`. Throws ConfigError for an unreadable or empty file,
/// invalid YAML, unknown or missing keys, wrong types, and every Validate() problem (the first
/// one is reported).
core::config::RunConfig LoadRunConfig(const std::filesystem::path& path);

/// Same from YAML text; `file` is only used in messages.
core::config::RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& file);

/// ParseRunConfig without Validate: YAML syntax, known and required keys and value types only
/// (idl/files/config_reader.cpp). Throws ConfigError like ParseRunConfig.
core::config::RunConfig ReadRunConfig(const std::string& yaml_text, const std::string& file);

/// The resolved config as YAML (all keys, defaults filled in); ParseRunConfig(DumpRunConfig(c))
/// gives back c for every c that passes Validate (idl/files/config_writer.cpp). Doubles are
/// written as the shortest text that reads back exactly.
std::string DumpRunConfig(const core::config::RunConfig& config);

/// DumpRunConfig of `config` as read from the YAML text `source_yaml` (in block style), with
/// "# default" after every value the text leaves out (`swarm validate --explain`). Throws
/// YAML::Exception if `source_yaml` is not YAML (it has been read successfully before).
std::string DumpRunConfigMarkingDefaults(const core::config::RunConfig& config,
                                         const std::string& source_yaml);

}  // namespace swarm::runfiles
