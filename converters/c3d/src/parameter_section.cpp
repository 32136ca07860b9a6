#include "parameter_section.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "mmmsim/core/error.hpp"

namespace mmmsim::c3d::detail {
namespace {

/// Printable form of a name read from a (possibly hostile) file, for messages.
std::string printable(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  return s.size() > 40 ? out + "..." : out;
}

bool validType(int t) { return t == -1 || t == 1 || t == 2 || t == 4; }

struct RawParameter {
  int group_id;
  Parameter parameter;
};

}  // namespace

ParameterSet decodeParameterSection(const ByteView& in, std::size_t section_offset) {
  std::array<std::optional<ParameterGroup>, 128> groups_by_id;
  std::vector<int> group_order;
  std::vector<RawParameter> raw;
  std::size_t pos = section_offset + 4;
  const std::size_t size = in.size();
  while (pos < size) {
    const int name_length_byte = in.i8(pos, "the name length of a parameter entry");
    if (name_length_byte == 0) break;  // the usual end: zero-filled rest of the section
    const int group_byte = in.i8(pos + 1, "the group id of a parameter entry");
    if (group_byte == 0 || group_byte == -128)
      in.fail(pos + 1, "parameter entry with group id " + std::to_string(group_byte) + " (ids are 1..127)");
    const std::size_t name_length = static_cast<std::size_t>(name_length_byte < 0 ? -name_length_byte : name_length_byte);
    in.require(pos + 2, name_length, "a parameter name");
    std::string name(reinterpret_cast<const char*>(in.at(pos + 2)), name_length);
    const std::string label = (group_byte < 0 ? "group '" : "parameter '") + printable(name) + "'";
    const std::size_t pointer_at = pos + 2 + name_length;
    const int pointer = in.i16(pointer_at, "the offset pointer of " + label);
    if (pointer < 0) in.fail(pointer_at, "the offset pointer of " + label + " is negative (" + std::to_string(pointer) + ")");
    const std::size_t next = pointer_at + static_cast<std::size_t>(pointer);
    if (pointer != 0 && next > size)
      in.fail(pointer_at, "the offset pointer of " + label + " points to byte " + std::to_string(next) + ", past the end of the file (" +
                              std::to_string(size) + " bytes)");
    const std::size_t limit = pointer == 0 ? size : next;  // the entry must end before the next one starts
    const std::size_t body = pointer_at + 2;
    auto needWithin = [&](std::size_t at, std::size_t count, const std::string& what) {
      in.require(at, count, what + " of " + label);
      if (at + count > limit)
        in.fail(at, what + " of " + label + " (" + std::to_string(count) + " bytes) runs past the next entry at byte " + std::to_string(limit));
    };
    // Descriptions are clipped rather than rejected: they carry no layout information.
    auto description = [&](std::size_t at) {
      if (at >= limit) return std::string();
      const std::size_t length = in.u8(at, "a description length");
      const std::size_t available = limit - at - 1;
      return std::string(reinterpret_cast<const char*>(in.at(at + 1)), std::min(length, available));
    };

    if (group_byte < 0) {
      const int id = -group_byte;
      if (!groups_by_id[id]) {
        groups_by_id[id] = ParameterGroup{name, description(body), name_length_byte < 0};
        group_order.push_back(id);
      }
    } else {
      needWithin(body, 2, "the type and dimension count");
      const int type = in.i8(body, "a parameter type");
      if (!validType(type))
        in.fail(body, "unknown data type " + std::to_string(type) + " of " + label + " (expected -1, 1, 2 or 4)");
      const std::size_t dim_count = in.u8(body + 1, "a dimension count");
      needWithin(body + 2, dim_count, "the dimensions");
      Parameter p;
      p.name = name;
      p.locked = name_length_byte < 0;
      p.type = static_cast<ParameterType>(type);
      std::size_t count = 1;
      const std::size_t element_bytes = static_cast<std::size_t>(type < 0 ? 1 : type);
      for (std::size_t d = 0; d < dim_count; ++d) {
        const int dim = in.u8(body + 2 + d, "a dimension");
        p.dims.push_back(dim);
        count *= static_cast<std::size_t>(dim);
        if (count * element_bytes > limit) count = limit + 1;  // saturate; the check below reports it
      }
      const std::size_t data_at = body + 2 + dim_count;
      if (count > limit) in.fail(data_at, "the dimensions of " + label + " describe more data than the file holds");
      needWithin(data_at, count * element_bytes, "the data");
      const std::uint8_t* data = in.at(data_at);
      switch (p.type) {
        case ParameterType::Char: p.chars.assign(reinterpret_cast<const char*>(data), count); break;
        case ParameterType::Byte:
          p.numbers.reserve(count);
          for (std::size_t i = 0; i < count; ++i) p.numbers.push_back(data[i]);
          break;
        case ParameterType::Int16:
          p.numbers.reserve(count);
          for (std::size_t i = 0; i < count; ++i) p.numbers.push_back(decodeInt16(data + 2 * i, in.processor()));
          break;
        case ParameterType::Float:
          p.numbers.reserve(count);
          for (std::size_t i = 0; i < count; ++i) p.numbers.push_back(decodeFloat(data + 4 * i, in.processor()));
          break;
      }
      p.description = description(data_at + count * element_bytes);
      raw.push_back(RawParameter{group_byte, std::move(p)});
    }
    if (pointer == 0) break;
    pos = next;
  }

  ParameterSet set;
  for (int id : group_order) {
    ParameterGroup& g = set.addGroup(groups_by_id[id]->name, groups_by_id[id]->description);
    g.locked = groups_by_id[id]->locked;
  }
  for (RawParameter& r : raw) {
    if (!groups_by_id[r.group_id]) continue;  // orphan: no group of that id
    r.parameter.group = groups_by_id[r.group_id]->name;
    set.append(std::move(r.parameter));
  }
  return set;
}

namespace {

void put(std::string& out, std::uint8_t b) { out.push_back(static_cast<char>(b)); }

void putInt16(std::string& out, int value, Processor processor) {
  std::uint8_t b[2];
  encodeInt16(static_cast<std::int16_t>(value), processor, b);
  out.append(reinterpret_cast<const char*>(b), 2);
}

std::string clipped(const std::string& s, std::size_t max) { return s.size() > max ? s.substr(0, max) : s; }

/// Name length, group id, name; the pointer is patched once the entry's length is known.
std::size_t beginEntry(std::string& out, const std::string& name, bool locked, int group_byte) {
  if (name.empty() || name.size() > 127) throw UsageError("C3D writer: parameter/group name '" + name + "' must have 1..127 characters");
  const int length = static_cast<int>(name.size());
  put(out, static_cast<std::uint8_t>(locked ? -length : length));
  put(out, static_cast<std::uint8_t>(group_byte));
  out += name;
  const std::size_t pointer_at = out.size();
  out += std::string(2, '\0');
  return pointer_at;
}

void putDescription(std::string& out, const std::string& description) {
  const std::string d = clipped(description, 255);
  put(out, static_cast<std::uint8_t>(d.size()));
  out += d;
}

void putData(std::string& out, const Parameter& p, Processor processor) {
  const std::size_t count = p.elementCount();
  switch (p.type) {
    case ParameterType::Char: {
      std::string chars = p.chars;
      chars.resize(count, ' ');
      out += chars;
      break;
    }
    case ParameterType::Byte:
      for (std::size_t i = 0; i < count; ++i) {
        const double v = i < p.numbers.size() ? p.numbers[i] : 0.0;
        put(out, static_cast<std::uint8_t>(static_cast<int>(std::lround(std::isfinite(v) ? std::clamp(v, -128.0, 255.0) : 0.0)) & 0xff));
      }
      break;
    case ParameterType::Int16:
      for (std::size_t i = 0; i < count; ++i) {
        const double v = i < p.numbers.size() ? p.numbers[i] : 0.0;
        const long n = std::lround(std::isfinite(v) ? std::clamp(v, -32768.0, 65535.0) : 0.0);
        putInt16(out, static_cast<int>(n > 32767 ? n - 65536 : n), processor);
      }
      break;
    case ParameterType::Float:
      for (std::size_t i = 0; i < count; ++i) {
        std::uint8_t b[4];
        encodeFloat(static_cast<float>(i < p.numbers.size() ? p.numbers[i] : 0.0), processor, b);
        out.append(reinterpret_cast<const char*>(b), 4);
      }
      break;
  }
}

}  // namespace

std::string encodeParameterSection(const ParameterSet& set, Processor processor) {
  if (set.groups().size() > 127) throw UsageError("C3D writer: more than 127 parameter groups");
  std::string out(4, '\0');
  out[0] = 1;
  out[1] = 0x50;
  out[3] = static_cast<char>(static_cast<std::uint8_t>(processor));
  std::size_t last_pointer = std::string::npos;
  auto finishEntry = [&](std::size_t pointer_at, const std::string& what) {
    const std::size_t length = out.size() - pointer_at;
    if (length > 32767) throw UsageError("C3D writer: " + what + " needs " + std::to_string(length) + " bytes; a C3D entry holds at most 32767");
    std::uint8_t b[2];
    encodeInt16(static_cast<std::int16_t>(length), processor, b);
    out[pointer_at] = static_cast<char>(b[0]);
    out[pointer_at + 1] = static_cast<char>(b[1]);
    last_pointer = pointer_at;
  };
  for (std::size_t g = 0; g < set.groups().size(); ++g) {
    const ParameterGroup& group = set.groups()[g];
    const std::size_t at = beginEntry(out, group.name, group.locked, -static_cast<int>(g + 1));
    putDescription(out, group.description);
    finishEntry(at, "group " + group.name);
  }
  for (const Parameter& p : set.parameters()) {
    int id = 0;
    for (std::size_t g = 0; g < set.groups().size(); ++g)
      if (equalsIgnoreCase(set.groups()[g].name, p.group)) id = static_cast<int>(g + 1);
    if (id == 0) throw UsageError("C3D writer: parameter " + p.name + " names the missing group " + p.group);
    const std::string key = p.group + ":" + p.name;
    if (p.dims.size() > 255) throw UsageError("C3D writer: " + key + " has more than 255 dimensions");
    const std::size_t at = beginEntry(out, p.name, p.locked, id);
    put(out, static_cast<std::uint8_t>(static_cast<std::int8_t>(p.type)));
    put(out, static_cast<std::uint8_t>(p.dims.size()));
    for (int d : p.dims) {
      if (d < 0 || d > 255) throw UsageError("C3D writer: " + key + " has a dimension of " + std::to_string(d) + " (C3D allows 0..255)");
      put(out, static_cast<std::uint8_t>(d));
    }
    putData(out, p, processor);
    putDescription(out, p.description);
    finishEntry(at, key);
  }
  if (last_pointer != std::string::npos) out[last_pointer] = out[last_pointer + 1] = 0;  // the last entry points nowhere
  const std::size_t blocks = (out.size() + kBlockBytes - 1) / kBlockBytes;
  if (blocks > 255) throw UsageError("C3D writer: the parameter section needs " + std::to_string(blocks) + " blocks; C3D allows 255");
  out.resize(blocks * kBlockBytes, '\0');
  out[2] = static_cast<char>(blocks);
  return out;
}

}  // namespace mmmsim::c3d::detail
