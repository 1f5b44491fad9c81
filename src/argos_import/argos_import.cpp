#include "argos_import/argos_import.h"

#include <fmt/format.h>

#include <map>
#include <pugixml.hpp>
#include <stdexcept>

#include "argos_import/importer.h"
#include "config/config.h"
#include "config/file_io.h"

namespace sf {
namespace {

using argos_detail::Importer;
using argos_detail::kRoot;
using argos_detail::line_column;

std::string toml_comment(std::string_view text) { return one_line(text); }

}  // namespace

std::string_view dialect_name(ArgosDialect dialect) {
  switch (dialect) {
    case ArgosDialect::kCpfa:
      return "CPFA-ARGoS";
    case ArgosDialect::kArpcAuthors:
      return "the ARPC authors' code (Cluster-CPFA)";
    case ArgosDialect::kUnknown:
      break;
  }
  return "unknown loop functions";
}

ArgosImport import_argos_text(std::string_view xml_text, std::string_view source_name) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed =
      document.load_buffer(xml_text.data(), xml_text.size(), pugi::parse_default);
  if (!parsed) {
    const auto [line, column] = line_column(xml_text, parsed.offset);
    throw ConfigError(fmt::format("{}:{}:{}: XML syntax error: {}", quote_input(source_name), line,
                                  column, parsed.description()));
  }
  const pugi::xml_node root = document.document_element();
  if (std::string_view(root.name()) != kRoot)
    throw ConfigError(
        fmt::format("{}: not an ARGoS experiment file: the root element is <{}>, "
                    "expected <{}>",
                    quote_input(source_name), quote_input(root.name()), kRoot));
  ArgosImport imported = Importer(source_name).run(root);
  imported.source_name = std::string(source_name);
  validate_config(imported.config, quote_input(source_name));
  // The output must resolve to exactly this configuration when swarmforage reads it back.
  const SimConfig reread = parse_config_text(imported_toml(imported), "the imported TOML");
  if (config_hash(reread) != config_hash(imported.config))
    throw std::logic_error(
        "import-argos: the TOML it wrote does not read back to the same "
        "configuration");
  return imported;
}

ArgosImport import_argos_file(const std::string& path) {
  return import_argos_text(read_input_file(path, "ARGoS file"), path);
}

std::string imported_toml(const ArgosImport& imported) {
  std::string out = fmt::format(
      "# swarmforage experiment imported by `swarmforage import-argos` from\n"
      "#   {}\n"
      "# ({}). Each key names the ARGoS attribute it comes from;\n"
      "# every other key keeps swarmforage's default. What could not be mapped was listed on\n"
      "# stderr (docs/import-argos.md).\n",
      toml_comment(imported.source_name), dialect_name(imported.dialect));
  std::map<std::string, const ImportedKey*> by_key;
  for (const auto& key : imported.keys) by_key[key.key] = &key;
  std::string section;
  for (const auto& entry : config_entries(imported.config)) {
    const auto key = by_key.find(entry.key);
    if (key == by_key.end()) continue;
    const auto dot = entry.key.find('.');
    const std::string this_section = entry.key.substr(0, dot);
    if (this_section != section) {
      section = this_section;
      out += fmt::format("\n[{}]\n", section);
    }
    out += fmt::format("{} = {}  # {}\n", entry.key.substr(dot + 1), key->second->text,
                       toml_comment(key->second->source));
  }
  return out;
}

}  // namespace sf
