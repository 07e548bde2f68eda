#pragma once
// Gaussian files: the JSON form of an n-D normal distribution,
//
//   {"mean": [μ₁, …, μₙ], "cov": [[Σ₁₁, …, Σ₁ₙ], …, [Σₙ₁, …, Σₙₙ]]}
//
// read with line:col for syntax errors and a JSON path for everything else, validated by
// check_gaussian, and written with 17 significant digits (so a double survives the round trip).

#include <ndrender/core/json_reader.h>
#include <ndrender/math/gaussian.h>

#include <filesystem>
#include <string>

namespace ndr {

// Reads and validates a Gaussian file through the JSON reader (core/json_reader.h): every error
// names the file, line:col and JSON pointer, e.g. "G.json:3:7: /cov/1: \"cov\"[1] has 1
// numbers; expected 2 …", "G.json:2:10: /cov: is not positive definite …"; an unknown key is an
// error. `where` is the place that named the file (it is the file itself when empty).
Gaussian read_gaussian_file(const std::filesystem::path& path, const SourceLocation& where = {});

// The same from a JSON value (the root of a Gaussian file, or a value inside another document):
// {"mean": […], "cov": [[…], …]}, validated by check_gaussian, with errors at the values.
Gaussian gaussian_from_json(const JsonValue& value);

// {"mean": [...], "cov": [[...], ...]} with every number printed with 17 significant digits
// ("%.17g"), one covariance row per line, ending in a newline.
std::string gaussian_to_json(const Gaussian& g);

// Writes gaussian_to_json(g) to `path` atomically (core/atomic_file.h).
void write_gaussian_file(const std::filesystem::path& path, const Gaussian& g);

}  // namespace ndr
