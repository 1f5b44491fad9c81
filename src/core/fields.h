#pragma once
// Reflection of parameter structs for configuration: each params struct lists its
// fields once, with unit, range and a one-line doc, in a `visit_fields(FieldVisitor&)`
// member. Parsing, --set, printing, sweeps and the store columns all walk that list,
// so a new parameter is declared in exactly one place.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace sf {

struct RealRange {
  double min;
  double max;
  bool min_exclusive = false;  ///< true: value must be > min (e.g. sizes)
};

struct IntRange {
  std::int64_t min;
  std::int64_t max;
};

/// What a text field holds.
enum class TextKind {
  /// A file path. The configuration layer resolves a relative path (against the experiment
  /// file's folder, or the current directory for --set) and stores it absolute; "" = unset.
  kPath,
  /// Derived by the configuration layer (e.g. the SHA-256 of a path's content): printed,
  /// hashed and stored like any key, never set by a user.
  kDerived,
};

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void real(std::string_view key, double& value, RealRange range, std::string_view unit,
                    std::string_view doc) = 0;
  virtual void integer(std::string_view key, std::int64_t& value, IntRange range,
                       std::string_view doc) = 0;
  virtual void boolean(std::string_view key, bool& value, std::string_view doc) = 0;
  /// An enumeration stored as its index into `names`.
  virtual void choice(std::string_view key, int& index, std::span<const std::string_view> names,
                      std::string_view doc) = 0;
  /// Text (a path, or a derived digest); see TextKind.
  virtual void text(std::string_view key, std::string& value, TextKind kind,
                    std::string_view doc) = 0;
};

/// Visits an `enum class` field whose enumerators are 0..names.size()-1 in `names` order.
template <class Enum>
void visit_enum(FieldVisitor& v, std::string_view key, Enum& value,
                std::span<const std::string_view> names, std::string_view doc) {
  int index = static_cast<int>(value);
  v.choice(key, index, names, doc);
  value = static_cast<Enum>(index);
}

}  // namespace sf
