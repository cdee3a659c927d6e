#pragma once
/// @file
/// Strict JSON reading for the project's JSON inputs (ground_truth.json, suite baselines): what
/// nlohmann::json accepts silently and strict loading does not.

#include <nlohmann/json.hpp>
#include <string>

namespace bifurc {

/// Parses JSON text. A syntax error, a key twice in one object (nlohmann keeps the last), or
/// nesting deeper than 64 levels is an InputError naming `name`, the place and the value:
/// `truth.json: bifurcations[0].carina_mm: duplicate key`.
nlohmann::json ParseJsonStrict(const std::string& text, const std::string& name);

/// Reads and parses a JSON file (ReadTextFile, then ParseJsonStrict); an empty file is an
/// InputError ("PATH: empty file (expected WHAT)").
nlohmann::json ReadJsonFileStrict(const std::string& path, const std::string& what);

}  // namespace bifurc
