#pragma once
// ARGoS experiment files (CPFA-ARGoS, the ARPC authors' Cluster-CPFA) onto swarmforage's
// configuration: `swarmforage import-argos FILE.argos > experiment.toml`. The XML is read with
// pugixml; every attribute either becomes a configuration key (set through the config's own
// setter, so its range check applies), is understood as matching swarmforage's fixed model
// (ids, the 0.25 m nest, heading 0), or is listed as not mapped with the reason. What maps to
// what: docs/import-argos.md.
#include <string>
#include <string_view>
#include <vector>

#include "sim/sim_config.h"

namespace sf {

/// Which loop functions the file runs.
enum class ArgosDialect { kUnknown, kCpfa, kArpcAuthors };

/// One key the file sets, with the ARGoS attribute(s) it comes from.
struct ImportedKey {
  std::string key;     ///< "section.name"
  std::string text;    ///< canonical value text (as config_entries prints it)
  std::string source;  ///< e.g. "/argos-configuration/framework/experiment@ticks_per_second=16"
};

struct ArgosImport {
  std::string source_name;  ///< the file as named on the command line
  ArgosDialect dialect = ArgosDialect::kUnknown;
  SimConfig config;                   ///< defaults + every imported key, validated
  std::vector<ImportedKey> keys;      ///< in the order they were set
  std::vector<std::string> unmapped;  ///< "PATH[@attr=value] (reason)", document order
};

/// Imports XML text; `source_name` starts every error. Throws ConfigError (one line: the file,
/// then line:column for XML syntax, or the element/attribute path, and what was expected) for
/// text that is not XML, XML that is not an ARGoS file, a value that is not a number where
/// one is expected, and a value the configuration refuses (its range and cross-field checks).
ArgosImport import_argos_text(std::string_view xml_text, std::string_view source_name);
/// Reads the file (read_input_file's checks: missing, not a regular file, over 1 MiB) and
/// imports it.
ArgosImport import_argos_file(const std::string& path);

/// The experiment file: a header naming the source, then one [section] per section that has
/// imported keys, each key commented with its ARGoS attribute. `swarmforage run` accepts it as
/// is and resolves it to exactly `imported.config` (checked by import_argos_text).
std::string imported_toml(const ArgosImport& imported);

/// "CPFA-ARGoS", "the ARPC authors' code (Cluster-CPFA)" or "unknown loop functions".
std::string_view dialect_name(ArgosDialect dialect);

}  // namespace sf
