#pragma once
// The C3D parameter section as data: groups (POINT, ANALOG, TRIAL, …) holding typed parameters,
// looked up by "GROUP:NAME" (case-insensitive, as the C3D documentation recommends).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mmmsim::c3d {

/// Element type of a parameter; the value is the C3D type byte (-1 char, 1 byte, 2 int16, 4 float).
enum class ParameterType : std::int8_t { Char = -1, Byte = 1, Int16 = 2, Float = 4 };

/// One parameter. Multi-dimensional values are stored in C3D (Fortran) order: the first
/// dimension varies fastest; for Char data the first dimension is the string width.
struct Parameter {
  std::string group;  ///< group name as stored, e.g. "POINT"
  std::string name;   ///< parameter name as stored, e.g. "LABELS"
  std::string description;
  bool locked = false;  ///< a negative name length in the file
  ParameterType type = ParameterType::Int16;
  std::vector<int> dims;        ///< 0..255 each; empty = scalar
  std::string chars;            ///< Char data: all bytes, dims[0]-wide columns
  std::vector<double> numbers;  ///< Byte (0..255), Int16 (signed) or Float data

  /// Product of dims (1 for a scalar).
  std::size_t elementCount() const;
  /// Char data split into dims[0]-wide strings, trailing blanks and NULs removed.
  std::vector<std::string> strings() const;
  /// strings()[0], or "" when there is none.
  std::string string() const;
  /// numbers[i]; NaN when out of range or not numeric.
  double number(std::size_t i = 0) const;
  /// numbers[i] of an Int16 parameter read as unsigned 16-bit (C3D stores counts > 32767 so).
  long unsigned16(std::size_t i = 0) const;

  static Parameter ofInt16(std::string group, std::string name, std::vector<int> values, bool scalar = true);
  static Parameter ofFloat(std::string group, std::string name, std::vector<double> values, bool scalar = true);
  static Parameter ofStrings(std::string group, std::string name, const std::vector<std::string>& values);
  /// One string stored as a 1-D char array.
  static Parameter ofString(std::string group, std::string name, const std::string& value);
};

struct ParameterGroup {
  std::string name;
  std::string description;
  bool locked = false;
};

/// Groups and parameters in file order.
class ParameterSet {
 public:
  /// "GROUP:NAME", case-insensitive; nullptr when absent.
  const Parameter* find(std::string_view group_colon_name) const;
  const Parameter* find(std::string_view group, std::string_view name) const;
  const ParameterGroup* findGroup(std::string_view group) const;
  /// Adds the group if it is not there yet; returns it.
  ParameterGroup& addGroup(const std::string& name, const std::string& description = "");
  /// Inserts or replaces (same group and name); creates the group when needed.
  Parameter& set(Parameter parameter);
  /// Appends without looking for an existing GROUP:NAME (the reader uses it; find() returns the
  /// first of equal names). The group must exist.
  Parameter& append(Parameter parameter);
  /// Removes GROUP:NAME; returns whether it was there.
  bool erase(std::string_view group, std::string_view name);
  /// Removes every parameter for which `drop` is true (one pass); returns how many.
  std::size_t eraseIf(const std::function<bool(const Parameter&)>& drop);

  const std::vector<ParameterGroup>& groups() const { return groups_; }
  const std::vector<Parameter>& parameters() const { return parameters_; }

 private:
  std::vector<ParameterGroup> groups_;
  std::vector<Parameter> parameters_;
};

/// ASCII case-insensitive equality.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

/// The strings of GROUP:BASE followed by GROUP:BASE2, GROUP:BASE3, … (C3D splits lists longer
/// than 255 entries so, e.g. POINT:LABELS, LABELS2). Stops at the first missing continuation.
std::vector<std::string> continuedStrings(const ParameterSet& set, std::string_view group, std::string_view base);

}  // namespace mmmsim::c3d
