#pragma once
// Gaussian files: the JSON form of an n-D normal distribution,
//
//   {"mean": [μ₁, …, μₙ], "cov": [[Σ₁₁, …, Σ₁ₙ], …, [Σₙ₁, …, Σₙₙ]]}
//
// read with line:col for syntax errors and a JSON path for everything else, validated by
// check_gaussian, and written with 17 significant digits (so a double survives the round trip).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "math/gaussian.h"

namespace ndr {

// Reads and validates a Gaussian file. Throws InputError naming the file: "G.json: cannot open
// ...", "G.json:3:7: syntax error ...", "G.json: /cov/1/0: expected a number, got string",
// "G.json: /cov: is not positive definite ...". `//` and `/* */` comments are allowed.
Gaussian read_gaussian_file(const std::filesystem::path& path);

// The same from an already parsed JSON value (e.g. inside a scene). where.json_path is the
// pointer to `value`; errors name the paths below it. Unknown keys are an error.
Gaussian gaussian_from_json(const nlohmann::json& value, const SourceLocation& where);

// {"mean": [...], "cov": [[...], ...]} with every number printed with 17 significant digits
// ("%.17g"), one covariance row per line, ending in a newline.
std::string gaussian_to_json(const Gaussian& g);

// Writes gaussian_to_json(g) to `path` atomically (core/atomic_file.h).
void write_gaussian_file(const std::filesystem::path& path, const Gaussian& g);

// Parses a whole JSON file (comments allowed) with file:line:col errors; shared by the Gaussian
// readers. Throws InputError.
nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace ndr
