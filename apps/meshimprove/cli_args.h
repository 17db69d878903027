// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Hand-written command-line parsing for meshimprove: the tool must not pull in
// any dependency beyond CGAL, and its needs are small.

#ifndef MESHIMPROVE_CLI_ARGS_H
#define MESHIMPROVE_CLI_ARGS_H

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace meshimprove {

// The exit codes documented in `meshimprove --help`.
enum Exit_code : int
{
  exit_success = 0,
  exit_bad_command_line = 1,
  exit_bad_input = 2,
  exit_processing_error = 3,
  exit_cannot_write = 4
};

// Ends the run: `main()` prints the message as the single error line and
// returns `exit_code`. Every expected failure goes through it, so the error
// path is the same for all commands.
struct Cli_error : std::runtime_error
{
  int exit_code;
  Cli_error(int code, const std::string& message) : std::runtime_error(message), exit_code(code) {}
};

inline Cli_error usage_error(const std::string& command, const std::string& message)
{
  const std::string help = command.empty() ? "meshimprove --help" : "meshimprove " + command + " --help";
  return Cli_error(exit_bad_command_line, message + " (see '" + help + "')");
}

struct Option_spec
{
  std::string name; // with its dashes, "--iterations"
  bool takes_value;
};

// The arguments of one subcommand. Options may come before, between or after
// the positional arguments, as "--name value" or "--name=value"; a later
// occurrence of an option overrides an earlier one; "--" ends the options, so
// that a file named "--x.off" can still be given. "-h" is "--help".
class Arguments
{
public:
  Arguments(const std::vector<std::string>& args, const std::vector<Option_spec>& allowed, const std::string& command)
  {
    bool options_ended = false;
    for(std::size_t i = 0; i < args.size(); ++i)
    {
      std::string arg = args[i];
      if(options_ended || arg.size() < 2 || arg[0] != '-')
      {
        // A lone "-" is positional too: it could only be a file name.
        positional_.push_back(arg);
        continue;
      }
      if(arg == "--")
      {
        options_ended = true;
        continue;
      }
      if(arg == "-h") arg = "--help";
      std::optional<std::string> inline_value;
      const std::size_t equal = arg.find('=');
      if(arg.compare(0, 2, "--") == 0 && equal != std::string::npos)
      {
        inline_value = arg.substr(equal + 1);
        arg = arg.substr(0, equal);
      }
      const Option_spec* spec = nullptr;
      for(const Option_spec& s : allowed)
        if(s.name == arg) spec = &s;
      if(spec == nullptr) throw usage_error(command, "unknown option '" + arg + "'");
      if(!spec->takes_value)
      {
        if(inline_value) throw usage_error(command, "option '" + arg + "' takes no value");
        values_[arg] = std::string();
        continue;
      }
      if(inline_value)
        values_[arg] = *inline_value;
      else if(i + 1 < args.size())
        values_[arg] = args[++i]; // taken as is, even when it starts with '-': "--jitter -1" is a bad value, not a missing one
      else
        throw usage_error(command, "option '" + arg + "' needs a value");
    }
  }

  bool has(const std::string& name) const { return values_.count(name) != 0; }

  std::optional<std::string> value(const std::string& name) const
  {
    const auto it = values_.find(name);
    if(it == values_.end()) return std::nullopt;
    return it->second;
  }

  const std::vector<std::string>& positional() const { return positional_; }

  // The option whose value `accepts` (e.g. looks like a file name), if any:
  // to tell the user that an option without its value took the next argument.
  template <typename Predicate>
  std::optional<std::string> option_whose_value(Predicate accepts) const
  {
    for(const auto& [name, value] : values_)
      if(!value.empty() && accepts(value)) return name;
    return std::nullopt;
  }

private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// Whole-string parse of a decimal integer in [lo, hi]; std::stoul would accept
// "12abc", " 12" and "-1" (wrapped around).
inline std::uint64_t parse_integer(const std::string& text, const std::string& option, std::uint64_t lo,
                                   std::uint64_t hi, const std::string& command)
{
  const auto bad = [&] {
    return usage_error(command, "option '" + option + "' needs an integer in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "], got '" + text + "'");
  };
  if(text.empty() || text.size() > 20) throw bad();
  for(char c : text)
    if(c < '0' || c > '9') throw bad();
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if(errno == ERANGE || *end != '\0' || v < lo || v > hi) throw bad();
  return v;
}

// Whole-string parse of a finite real number that `valid` accepts; `expected`
// says which ones it does in the error message ("a number >= 0").
template <typename Valid>
double parse_real_if(const std::string& text, const std::string& option, const Valid& valid,
                     const std::string& expected, const std::string& command)
{
  const auto bad = [&] {
    return usage_error(command, "option '" + option + "' needs " + expected + ", got '" + text + "'");
  };
  if(text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) throw bad();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if(*end != '\0' || std::isnan(v) || (!std::isfinite(v) && errno != ERANGE)) throw bad(); // "nan", "inf"
  // Too small for a double ("1e-400"): strtod gives 0 or the nearest
  // subnormal, which is the number meant, to rounding. Too large ("1e400"): a
  // number still, so say so rather than that it is none.
  if(errno == ERANGE && !std::isfinite(v))
    throw usage_error(command, "option '" + option + "' needs " + expected + ", got '" + text +
                                 "', which is beyond the largest double (about 1.797e308)");
  if(!valid(v)) throw bad();
  return v;
}

// Whole-string parse of a finite real number in [lo, hi].
inline double parse_real(const std::string& text, const std::string& option, double lo, double hi,
                         const std::string& command)
{
  std::ostringstream range;
  range << "a number in [" << lo << ", " << hi << "]";
  return parse_real_if(text, option, [&](double v) { return v >= lo && v <= hi; }, range.str(), command);
}

} // namespace meshimprove

#endif // MESHIMPROVE_CLI_ARGS_H
