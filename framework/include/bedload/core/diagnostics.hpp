// Diagnostics: problems found in user input, each with a source location and
// the key path inside the workflow, collected so that all of them are reported
// together (`FILE:LINE:COL: key.path: message`).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "bedload/core/export.hpp"

namespace bedload {

struct BEDLOAD_API SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

struct BEDLOAD_API Diagnostic {
  SourceLocation where;
  std::string key_path;
  std::string message;

  std::string format() const;
};

class BEDLOAD_API Diagnostics {
 public:
  void add(SourceLocation where, std::string key_path, std::string message);
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string format() const;  // one line per diagnostic
  // Throws InputError when any diagnostic was collected.
  void throwIfAny() const;

 private:
  std::vector<Diagnostic> items_;
};

// Invalid user input: nothing was run (exit code 2).
class BEDLOAD_API InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(SourceLocation where, std::string key_path, std::string message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The simulation itself failed: NaN, escaped particles, divergence (exit code 3).
class BEDLOAD_API SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A plugin library could not be used (load failure, ABI mismatch, duplicate type).
class BEDLOAD_API PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Edit distance used for "did you mean" suggestions.
BEDLOAD_API std::size_t editDistance(const std::string& a, const std::string& b);
// The closest candidate within a small distance, or an empty string.
BEDLOAD_API std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
// " (did you mean 'x'?)" for the closest candidate, or an empty string.
BEDLOAD_API std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);
// "a, b, c" for messages.
BEDLOAD_API std::string joinNames(const std::vector<std::string>& names);

}  // namespace bedload
