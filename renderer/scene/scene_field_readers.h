#pragma once
// The scene parser's readers of JSON values (scene/scene_parser.cpp): each returns a function of
// the JSON value, so that a member reads in one line, and records a wrong value in the document
// instead of stopping, so that `check` reports every error at once. Internal to the parser.

#include <ndrender/core/json_reader.h>
#include <ndrender/scene/css_colors.h>
#include <ndrender/scene/number_table.h>
#include <ndrender/scene/scene_description.h>
#include <ndrender/scene/scene_key_table.h>

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace ndr::scene_fields {

// ---- values -------------------------------------------------------------------------------------
// Each reader returns a function of the JSON value, so that a member reads in one line:
// read(v, "opacity", s.opacity, number("an opacity 0 … 1")).
//
// All the errors at once: a value that is wrong is recorded in the document (record_error) and
// the reading goes on with the next member or element, its field left empty; parse_scene() then
// throws every error with the unknown keys, in the order of the text. The description of a scene
// with errors is never built.

// Runs f(), which reads `v`; an InputError it throws is recorded, and the reading goes on.
template <class F>
void attempt(const JsonValue& v, F&& f) {
  try {
    f();
  } catch (const InputError&) {
    v.document().record_error(v);
  }
}
// f(v[i]) for each element of the array `v`, each attempted on its own.
template <class F>
void each(const JsonValue& v, F&& f) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const JsonValue e = v[i];
    attempt(e, [&] { f(e); });
  }
}

inline auto number(std::string expected) {
  return [expected](const JsonValue& v) {
    return Located<double>{v.as_number(expected), v.where()};
  };
}
inline auto integer(std::string expected) {
  return [expected](const JsonValue& v) {
    return Located<long long>{v.as_integer(expected), v.where()};
  };
}
inline auto string_value(std::string expected) {
  return [expected](const JsonValue& v) {
    return Located<std::string>{v.as_string(expected), v.where()};
  };
}
inline auto boolean(std::string expected) {
  return [expected](const JsonValue& v) {
    if (!v.is_boolean()) v.wrong_type(expected);
    return Located<bool>{v.boolean(), v.where()};
  };
}
inline auto numbers(std::string expected) {
  return [expected](const JsonValue& v) {
    const std::size_t n = v.as_array(expected);
    NumberList list{v.where(), {}};
    const auto element = number("a number (in " + expected + ")");
    list.values.reserve(n);
    each(v, [&](const JsonValue& e) { list.values.push_back(element(e)); });
    return list;
  };
}
inline auto matrix(std::string expected) {
  return [expected](const JsonValue& v) {
    if (!v.is_array() || v.size() == 0 || !v[0].is_array()) v.wrong_type(expected);
    MatrixDescription m{v.where(), {}};
    const auto row = numbers("a row of numbers (in " + expected + ")");
    m.rows.reserve(v.size());
    each(v, [&](const JsonValue& e) { m.rows.push_back(row(e)); });
    return m;
  };
}
// A list of lists of numbers into a NumberTable (number_table.h): each row an array of
// `min_row` … `max_row` elements (else `row_expected`), each a number, or with `integers` an
// integer (`element_expected`). A wrong number is recorded and the row goes on; with `integers`
// the row stops at its first wrong element (an index list is read whole or not at all).
struct TableRules {
  std::string expected, row_expected, element_expected;
  std::size_t min_row = 0, max_row = static_cast<std::size_t>(-1);
  bool integers = false;
};
inline auto number_table(TableRules rules) {
  return [rules](const JsonValue& v) {
    const std::size_t rows = v.as_array(rules.expected);
    NumberTable t;
    t.where = v.where();
    t.row_end.reserve(rows);
    t.row_places.reserve(rows);
    each(v, [&](const JsonValue& row) {
      if (!row.is_array() || row.size() < rules.min_row || row.size() > rules.max_row)
        row.wrong_type(rules.row_expected);
      const auto p = row.position();
      t.add_row({p.line, p.column});
      const auto element = [&](const JsonValue& e) {
        const double x = rules.integers ? static_cast<double>(e.as_integer(rules.element_expected))
                                        : e.as_number(rules.element_expected);
        const auto q = e.position();
        t.add_value(x, {q.line, q.column});
      };
      if (rules.integers)
        for (std::size_t k = 0; k < row.size(); ++k) element(row[k]);
      else
        each(row, element);
    });
    return t;
  };
}
// A list of `count`-element integer tuples, e.g. edges [a, b].
template <class Tuple, class Make>
auto tuples(std::string list_expected, std::string tuple_expected, std::size_t count, Make make) {
  return [=](const JsonValue& v) {
    std::vector<Tuple> out;
    out.reserve(v.as_array(list_expected));
    each(v, [&](const JsonValue& e) {
      if (!e.is_array() || e.size() != count) e.wrong_type(tuple_expected);
      out.push_back(make(e));
    });
    return out;
  };
}

inline int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

inline Located<SrgbColor> color(const JsonValue& v) {
  static const std::string expected =
      "a colour \"#rrggbb\" or [r, g, b] with sRGB components 0 … 1, or a CSS colour name";
  if (v.is_string()) {
    const std::string& s = v.string();
    const auto byte = [](std::uint32_t rgb, int k) {
      return ((rgb >> (16 - 8 * k)) & 255) / 255.0;
    };
    if (s.empty() || s[0] != '#') {
      const auto named = css_named_color(s);
      if (!named)
        v.fail(v.name() + " is \"" + printable(s) + "\", not a colour" + css_color_hint(s) +
               "; expected " + expected);
      return {{byte(*named, 0), byte(*named, 1), byte(*named, 2)}, v.where()};
    }
    bool ok = s.size() == 7;
    for (std::size_t i = 1; ok && i < 7; ++i) ok = hex_digit(s[i]) >= 0;
    if (!ok) v.fail(v.name() + " is \"" + printable(s) + "\", not a colour; expected " + expected);
    std::uint32_t rgb = 0;
    for (std::size_t i = 1; i < 7; ++i)
      rgb = rgb * 16 + static_cast<std::uint32_t>(hex_digit(s[i]));
    return {{byte(rgb, 0), byte(rgb, 1), byte(rgb, 2)}, v.where()};
  }
  if (!v.is_array()) v.wrong_type(expected);
  if (v.size() != 3)
    v.fail(v.name() + " has " + std::to_string(v.size()) + " components; expected " + expected);
  const auto component = number(expected);
  return {{component(v[0]).value, component(v[1]).value, component(v[2]).value}, v.where()};
}

// Member `key` of `object` read into `field`, if present (an error in it recorded).
template <class T, class Read>
void read(const JsonValue& object, std::string_view key, T& field, Read read_value) {
  if (const auto x = object.member(key)) attempt(*x, [&] { field = read_value(*x); });
}
// A key of the table (scene_key_table.h), read with its name and its type's "expected …".
template <class T>
auto reader_for(const SceneKey& key) {
  const std::string expected(key.type_expected);
  if constexpr (std::is_same_v<T, Located<double>>)
    return number(expected);
  else if constexpr (std::is_same_v<T, Located<long long>>)
    return integer(expected);
  else if constexpr (std::is_same_v<T, Located<bool>>)
    return boolean(expected);
  else if constexpr (std::is_same_v<T, Located<std::string>>)
    return string_value(expected);
  else
    return numbers(expected);  // a list key, e.g. [dx, dy]
}
template <class T>
void read(const JsonValue& object, const SceneKey& key, std::optional<T>& field) {
  read(object, key.name, field, reader_for<T>(key));
}
// Member `key`, which must be present: when it is not, `message` is recorded at the object.
inline std::optional<JsonValue> required(const JsonValue& object, std::string_view key,
                                         const std::string& message) {
  const auto x = object.member(key);
  if (x) return x;
  try {
    object.fail(message);
  } catch (const InputError&) {
    object.document().record_error();
  }
  return std::nullopt;
}
// required() read into `field`.
template <class T, class Read>
void read_required(const JsonValue& object, std::string_view key, const std::string& message,
                   T& field, Read read_value) {
  if (const auto x = required(object, key, message)) attempt(*x, [&] { field = read_value(*x); });
}

}  // namespace ndr::scene_fields
