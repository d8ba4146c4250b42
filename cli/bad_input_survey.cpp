// cli/bad_input_survey.cpp — see bad_input_survey.hpp.
#include "bad_input_survey.hpp"
#include "output_files.hpp"

#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <sstream>
#include <string>
#include <tuple>

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

namespace orientcheck::cli {

namespace {

// One observation per line, fields separated by tabs (exact() text has neither tabs nor newlines);
// the child writes them with output_files.hpp's write_all.
std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    out.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return out;
    start = tab + 1;
  }
}

/// Fill the next 64 KiB of stack below the caller with `pattern` (the frames of the probe called
/// next reuse it) and make malloc fill fresh and freed blocks with it (glibc's M_PERTURB).
[[gnu::noinline]] void paint_memory(unsigned char pattern) {
  volatile unsigned char stack[64 * 1024];
  for (std::size_t i = 0; i < sizeof stack; ++i) stack[i] = pattern;
  ::mallopt(M_PERTURB, pattern);
}

bool same_observations(const BadInputSurveyRow& a, const BadInputSurveyRow& b) {
  if (a.observations.size() != b.observations.size()) return false;
  for (std::size_t i = 0; i < a.observations.size(); ++i)
    if (a.observations[i].outcome != b.observations[i].outcome || a.observations[i].result != b.observations[i].result)
      return false;
  return true;
}

/// The probe, twice, over memory pre-filled with two different byte patterns: a library that
/// reads uninitialized memory for this input (Eigen's float JacobiSVD of a NaN matrix does) gives
/// results that change from run to run; the survey reports that instead of one arbitrary result.
BadInputSurveyRow probe_twice(const std::function<BadInputSurveyRow(std::size_t)>& probe, std::size_t i) {
  paint_memory(0x00);
  BadInputSurveyRow first = probe(i);
  paint_memory(0xA5);
  const BadInputSurveyRow second = probe(i);
  ::mallopt(M_PERTURB, 0);
  if (!same_observations(first, second)) {
    first.observations.clear();
    first.failure = "nondeterministic: the result depends on uninitialized memory (two evaluations over memory "
                    "pre-filled with different bytes disagree)";
  }
  return first;
}

BadInputSurveyRow run_in_child(const std::function<BadInputSurveyRow(std::size_t)>& probe,
                               const std::function<BadInputSurveyRow(std::size_t)>& header, std::size_t i,
                               double timeout_seconds) {
  BadInputSurveyRow row = header ? header(i) : BadInputSurveyRow{};
  int fds[2];
  if (::pipe(fds) != 0) {
    row.failure = std::string("not run: pipe failed: ") + std::strerror(errno);
    return row;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    row.failure = std::string("not run: fork failed: ") + std::strerror(errno);
    return row;
  }
  if (pid == 0) {
    ::close(fds[0]);
    const rlimit no_core{0, 0};  // a library that crashes here should not leave a core file behind
    ::setrlimit(RLIMIT_CORE, &no_core);
    ::alarm(static_cast<unsigned>(timeout_seconds + 0.5));
    const BadInputSurveyRow r = probe_twice(probe, i);
    std::string out = r.function + "\t" + std::to_string(static_cast<int>(r.input)) + "\t" + r.failure + "\n";
    for (const BadInputObservation& o : r.observations)
      out += o.input + "\t" + std::to_string(static_cast<int>(o.outcome)) + "\t" + o.result + "\n";
    output_detail::write_all(fds[1], out);
    ::close(fds[1]);
    ::_exit(0);  // no atexit handlers, no flushing of the parent's buffers
  }
  ::close(fds[1]);
  std::string data;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::istringstream lines(data);
  std::string line;
  bool first = true;
  while (std::getline(lines, line)) {
    const std::vector<std::string> f = split_tabs(line);
    if (first) {
      if (f.size() == 3) {
        row.function = f[0];
        row.input = static_cast<BadInput>(std::stoi(f[1]));
        row.failure = f[2];
      }
      first = false;
    } else if (f.size() == 3) {
      row.observations.push_back({f[0], static_cast<BadInputOutcome>(std::stoi(f[1])), f[2]});
    }
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    row.failure = sig == SIGALRM ? fmt::format("hung (no result within {:.0f} s)", timeout_seconds)
                                 : fmt::format("crashed (signal {}: {})", sig, ::strsignal(sig));
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    row.failure = fmt::format("exited with status {}", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  return row;
}

std::string outcome_list(const SurveyLine& l) {
  std::string s;
  for (const auto& [name, n] : l.outcomes)
    s += (s.empty() ? "" : ", ") + (static_cast<int>(l.outcomes.size()) == 1 ? name : fmt::format("{} ({} of {})", name, n, l.variants));
  if (!l.failure.empty()) s += (s.empty() ? "" : "; ") + l.failure;
  return s;
}

std::string md(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

}  // namespace

std::vector<BadInputSurveyRow> run_bad_input_survey(const std::function<std::size_t()>& count,
                                                    const std::function<BadInputSurveyRow(std::size_t)>& probe,
                                                    const std::function<BadInputSurveyRow(std::size_t)>& header,
                                                    double timeout_seconds) {
  std::vector<BadInputSurveyRow> rows;
  if (!count || !probe) return rows;
  const std::size_t n = count();
  for (std::size_t i = 0; i < n; ++i) rows.push_back(run_in_child(probe, header, i, timeout_seconds));
  return rows;
}

const char* to_string(SurveyStatus s) {
  switch (s) {
    case SurveyStatus::as_documented: return "as documented";
    case SurveyStatus::breaks_documentation: return "breaks its documentation";
    case SurveyStatus::undocumented: return "undocumented";
    case SurveyStatus::silent: return "undocumented, silent";
    case SurveyStatus::crashed: return "crashed or hung";
  }
  return "?";
}

std::vector<SurveyLine> survey_lines(const std::string& library, const std::string& precision,
                                     const std::map<std::string, std::string>& library_functions,
                                     const std::vector<DeclaredBadInput>& declared,
                                     const std::vector<BadInputSurveyRow>& rows) {
  std::vector<SurveyLine> out;
  for (const BadInputSurveyRow& r : rows) {
    SurveyLine l;
    l.library = library;
    l.function = r.function.empty() ? "(probe did not start)" : r.function;
    const auto lf = library_functions.find(l.function.substr(0, l.function.find('[')));
    if (lf != library_functions.end()) l.library_functions = lf->second;
    l.input = r.input;
    l.failure = r.failure;
    l.variants = static_cast<int>(r.observations.size());
    l.precisions.insert(precision);
    for (const BadInputObservation& o : r.observations) ++l.outcomes[to_string(o.outcome)];
    for (const DeclaredBadInput& d : declared)
      if (d.function == r.function && d.input == r.input) l.documented = d;
    if (!r.observations.empty()) l.example = r.observations.front();
    const auto first_with = [&](auto pred) {
      for (const BadInputObservation& o : r.observations)
        if (pred(o)) return std::optional<BadInputObservation>(o);
      return std::optional<BadInputObservation>();
    };
    if (!r.failure.empty()) {
      l.status = SurveyStatus::crashed;
    } else if (l.documented) {
      const auto broken = first_with([&](const BadInputObservation& o) { return o.outcome != l.documented->outcome; });
      l.status = broken ? SurveyStatus::breaks_documentation : SurveyStatus::as_documented;
      if (broken) l.example = *broken;
    } else {
      const auto hidden = first_with([&](const BadInputObservation& o) {
        return is_non_finite_input(r.input) && o.outcome != BadInputOutcome::non_finite;
      });
      l.status = hidden ? SurveyStatus::silent : SurveyStatus::undocumented;
      if (hidden) l.example = *hidden;
    }
    out.push_back(std::move(l));
  }
  return out;
}

std::vector<SurveyLine> merge_precisions(std::vector<SurveyLine> lines) {
  std::vector<SurveyLine> out;
  // Same library, function, input, outcomes, status and failure: one line for its precisions.
  const auto key = [](const SurveyLine& l) {
    return std::make_tuple(l.library, l.function, static_cast<int>(l.input), l.outcomes, static_cast<int>(l.status), l.failure);
  };
  for (SurveyLine& l : lines) {
    bool merged = false;
    for (SurveyLine& m : out)
      if (key(m) == key(l)) {
        m.precisions.insert(l.precisions.begin(), l.precisions.end());
        merged = true;
        break;
      }
    if (!merged) out.push_back(std::move(l));
  }
  return out;
}

std::string survey_markdown(const std::vector<SurveyLine>& lines, const std::string& command) {
  std::ostringstream s;
  s << "\n## Bad input: what each function does with NaN, Inf and zero\n\n"
       "Every function of every adapter fed each class of bad input in every variant (each component NaN, +Inf and "
       "−Inf in turn, signed zeros; the rest of the input an ordinary rotation), each probe in a child process "
       "(properties/include/orientcheck/bad_input_probes.hpp, cli/bad_input_survey.hpp). Where the library documents "
       "the result (the adapter quotes the line), the result is held to it — by this survey and by the law "
       "`bad_input.documented.<input>[<function>]`, whose failure is a ranked finding above. Where it documents nothing, the "
       "behaviour is a note, not a finding: *silent* marks a NaN/Inf input answered with a finite value (a caller "
       "cannot tell), which is worth documenting or changing. Generated by:\n\n    "
    << command << "\n\n";
  std::map<std::string, std::array<int, 5>> counts;
  for (const SurveyLine& l : lines) ++counts[l.library][static_cast<std::size_t>(l.status)];
  s << "| library | as documented | breaks its documentation | undocumented | undocumented, silent | crashed or hung |\n"
       "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& [lib, c] : counts)
    s << "| " << lib << " | " << c[0] << " | " << c[1] << " | " << c[2] << " | " << c[3] << " | " << c[4] << " |\n";
  const auto table = [&](const char* title, auto pred, bool with_doc) {
    std::ostringstream t;
    int n = 0;
    for (const SurveyLine& l : lines) {
      if (!pred(l)) continue;
      ++n;
      t << "| " << l.library << " | " << join(l.precisions) << " | `" << md(l.function) << "`"
        << (l.library_functions.empty() ? "" : " (" + md(l.library_functions) + ")") << " | " << describe(l.input)
        << " | " << md(outcome_list(l)) << " | ";
      if (with_doc && l.documented) t << to_string(l.documented->outcome) << ": " << md(l.documented->evidence) << " | ";
      t << "`" << md(l.example.input) << "` → `" << md(l.example.result) << "` |\n";
    }
    s << "\n### " << title << " (" << n << ")\n\n";
    if (n == 0) {
      s << "None.\n";
      return;
    }
    s << "| library | precisions | function | input | outcomes (variants) | " << (with_doc ? "documented | " : "")
      << "example |\n|---|---|---|---|---|" << (with_doc ? "---|" : "") << "---|\n"
      << t.str();
  };
  table("Crashed or hung", [](const SurveyLine& l) { return l.status == SurveyStatus::crashed; }, false);
  table("Breaks its documentation", [](const SurveyLine& l) { return l.status == SurveyStatus::breaks_documentation; }, true);
  table("Undocumented, silent: a finite result for a NaN/Inf input",
        [](const SurveyLine& l) { return l.status == SurveyStatus::silent; }, false);
  table("As documented", [](const SurveyLine& l) { return l.status == SurveyStatus::as_documented; }, true);
  table("Undocumented", [](const SurveyLine& l) { return l.status == SurveyStatus::undocumented; }, false);
  return s.str();
}

nlohmann::ordered_json survey_json(const std::vector<SurveyLine>& lines) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const SurveyLine& l : lines) {
    nlohmann::ordered_json x = {{"library", l.library},
                        {"precisions", l.precisions},
                        {"function", l.function},
                        {"library_functions", l.library_functions},
                        {"input", to_string(l.input)},
                        {"variants", l.variants},
                        {"outcomes", l.outcomes},
                        {"status", to_string(l.status)},
                        {"example", {{"input", l.example.input}, {"result", l.example.result}}}};
    if (!l.failure.empty()) x["failure"] = l.failure;
    if (l.documented)
      x["documented"] = {{"outcome", to_string(l.documented->outcome)}, {"evidence", l.documented->evidence}};
    a.push_back(x);
  }
  return a;
}

}  // namespace orientcheck::cli
