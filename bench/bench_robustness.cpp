// A robustness campaign against the command line, as issue 14 ran it by hand: seeded mutants of
// every input class (STEP models, ia-problem files, settings files, projects, option values) are
// given to `iastudio-cli` in a child process with a time limit, and each run is classed by how
// it ended. A run is right when it exits 0, 1 (bad input) or 2 (usage) and a failure says
// something on stderr; everything else is a finding: a signal (crash), the time limit (hang),
// exit 3 (internal error), a failure with no message, a sanitizer report on stderr, or a
// temporary file left in TMPDIR. Run it on the sanitizer build's CLI (cmake/sanitize.sh) to see
// sanitizer reports. Findings are kept (input, stderr) in --keep for reproducing.
// Usage: iastudio-bench-robustness --cli build-sanitize/app/iastudio-cli [--per-class N]
//        [--seed S] [--timeout S] [--keep DIR] [--output results.md]

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

enum class Outcome { Accepted, Refused, Crash, Hang, Internal, Silent, Sanitizer, Temporary };
constexpr Outcome kOutcomes[] = {Outcome::Accepted,  Outcome::Refused,  Outcome::Crash,
                                 Outcome::Hang,      Outcome::Internal, Outcome::Silent,
                                 Outcome::Sanitizer, Outcome::Temporary};
bool right(Outcome o) { return o == Outcome::Accepted || o == Outcome::Refused; }
const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Accepted:
      return "ran (exit 0)";
    case Outcome::Refused:
      return "refused with a message (exit 1, 2)";
    case Outcome::Crash:
      return "crash";
    case Outcome::Hang:
      return "hang";
    case Outcome::Internal:
      return "internal error (exit 3)";
    case Outcome::Silent:
      return "failure without a message";
    case Outcome::Sanitizer:
      return "sanitizer report";
    case Outcome::Temporary:
      return "temporary left";
  }
  return "?";
}

/// Runs the command with stdout and stderr to files in `dir` and TMPDIR=`dir`/tmp, killing it
/// (and its children: own process group) after `timeout` seconds.
Outcome run(const std::vector<std::string>& argv, const fs::path& dir, double timeout,
            std::string& errors) {
  fs::create_directories(dir / "tmp");
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  std::vector<std::string> env{"TMPDIR=" + (dir / "tmp").string()};
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("TMPDIR=", 0) != 0) env.emplace_back(*e);
  std::vector<char*> args, envp;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &files, &attributes, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) throw std::runtime_error("cannot run " + argv[0]);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  int status = 0;
  bool hung = false;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > until) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  errors = readFile(err);
  if (hung) return Outcome::Hang;
  static const std::regex sanitizer(
      "AddressSanitizer|UndefinedBehaviorSanitizer|runtime error:|"
      "LeakSanitizer|ThreadSanitizer");
  if (std::regex_search(errors, sanitizer)) return Outcome::Sanitizer;
  if (WIFSIGNALED(status)) return Outcome::Crash;
  const int code = WEXITSTATUS(status);
  if (code == 3) return Outcome::Internal;
  if (code != 0 && code != 1 && code != 2) return Outcome::Crash;  // e.g. ASan's abort code
  if (code != 0 && errors.find_first_not_of(" \n\t") == std::string::npos) return Outcome::Silent;
  if (!fs::is_empty(dir / "tmp")) return Outcome::Temporary;
  return code == 0 ? Outcome::Accepted : Outcome::Refused;
}

/// Seeded mutations of a text: byte flips, cuts, repeats, and edits of its numbers and words.
class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    // Mostly edits that keep the syntax (numbers, words), so that many mutants get past the
    // parser to the checks and the solver behind it.
    const int edits = 1 + static_cast<int>(pick(2));
    for (int k = 0; k < edits && !text.empty(); ++k) {
      switch (pick(10)) {
        case 0:  // flip a byte
          text[at(text)] = static_cast<char>(pick(256));
          break;
        case 1:  // truncate
          text.resize(at(text));
          break;
        case 2: {  // cut a span
          const size_t from = at(text);
          text.erase(from, std::min<size_t>(text.size() - from, 1 + pick(200)));
          break;
        }
        case 3: {  // repeat a span
          const size_t from = at(text);
          text.insert(from, text.substr(from, 1 + pick(400)));
          break;
        }
        case 4:
        case 5:
        case 6:
        case 7:
          text = replaceNumber(text);
          break;
        default:
          text = replaceWord(text);
      }
    }
    if (pick(40) == 0) text = nest(text);
    return text;
  }

  /// A hostile value for a number or an option.
  std::string hostileNumber() {
    static const char* values[] = {"1e999",
                                   "-1e999",
                                   "1e308",
                                   "-1e308",
                                   "0",
                                   "-0",
                                   "-1",
                                   "1e-320",
                                   "nan",
                                   "NaN",
                                   "inf",
                                   "-inf",
                                   "9223372036854775807",
                                   "9223372036854775808",
                                   "-9223372036854775809",
                                   "2147483647",
                                   "2147483648",
                                   "4294967297",
                                   "1099511627777",
                                   "0.5",
                                   "3.7",
                                   "1e18",
                                   "\"7\"",
                                   "null",
                                   "[]",
                                   "{}",
                                   "true",
                                   "",
                                   "0x10",
                                   "1,2",
                                   "abc",
                                   " 5",
                                   "5 ",
                                   "+3",
                                   "1e5",
                                   "99999999999999999999999999",
                                   "1",
                                   "2",
                                   "3",
                                   "4",
                                   "8",
                                   "12",
                                   "2.5"};
    return values[pick(sizeof(values) / sizeof(values[0]))];
  }

  size_t pick(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }

 private:
  size_t at(const std::string& text) { return pick(text.size()); }

  /// (position, length) of the first 20,000 matches.
  static std::vector<std::pair<size_t, size_t>> matches(const std::string& text,
                                                        const std::regex& pattern) {
    std::vector<std::pair<size_t, size_t>> spans;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
         it != std::sregex_iterator() && spans.size() < 20000; ++it)
      spans.push_back({static_cast<size_t>(it->position()), static_cast<size_t>(it->length())});
    return spans;
  }

  std::string replaceNumber(const std::string& text) {
    static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
    const auto spans = matches(text, number);
    if (spans.empty()) return text;
    const auto [from, length] = spans[pick(spans.size())];
    return text.substr(0, from) + hostileNumber() + text.substr(from + length);
  }

  std::string replaceWord(const std::string& text) {
    static const std::regex word(R"([A-Za-z_][A-Za-z_0-9]*)");
    const auto spans = matches(text, word);
    if (spans.size() < 2) return text;
    const auto [from, length] = spans[pick(spans.size())];
    const auto [other, otherLength] = spans[pick(spans.size())];
    return text.substr(0, from) + text.substr(other, otherLength) + text.substr(from + length);
  }

  std::string nest(const std::string& text) {  // deep brackets around the whole input
    const size_t depth = 1000 + pick(200000);
    return std::string(depth, '[') + text + std::string(depth, ']');
  }

  std::mt19937 rng_;
};

/// An option of `solve` with a value in its own format ("curve:N=K") whose numbers and ids are
/// drawn from valid and hostile ones; now and then the whole value mutated as text.
std::pair<std::string, std::string> optionValue(Mutator& m) {
  auto id = [&] {
    static const char* ids[] = {"1", "2", "7", "18", "0", "-1", "19", "99999999999999999999"};
    return m.pick(2) ? std::string(ids[m.pick(std::size(ids))]) : m.hostileNumber();
  };
  auto n = [&] { return m.hostileNumber(); };
  std::string option, value;
  switch (m.pick(12)) {
    case 0:
      option = "--time-limit", value = n();
      break;
    case 1:
      option = "--size", value = n();
      break;
    case 2:
      option = "--fix", value = "curve:" + id() + "=" + n();
      break;
    case 3:
      option = "--goal", value = "curve:" + id() + "=" + n();
      break;
    case 4:
      option = "--bounds", value = "curve:" + id() + "=" + n() + ":" + n();
      break;
    case 5:
      option = "--loop-min", value = "surface:" + id() + "=" + n();
      break;
    case 6:
      option = "--closed-curve-min", value = n();
      break;
    case 7: {
      static const char* kinds[] = {"volume", "surface", "curve", "vertex"};
      option = "--entity-size", value = std::string(kinds[m.pick(4)]) + ":" + id() + "=" + n();
      break;
    }
    case 8:
      option = "--sweep-direction", value = n() + "," + n() + "," + n();
      break;
    case 9:
      option = "--import-timeout", value = n();
      break;
    case 10:
      option = "--constraint", value = "c" + id() + " + c" + id() + " >= c" + id() + " + " + n();
      break;
    default: {
      static const char* schemes[] = {"map", "submap", "pave", "triprimitive", "sweep", ""};
      option = "--scheme", value = "surface:" + id() + "=" + schemes[m.pick(std::size(schemes))];
    }
  }
  if (m.pick(4) == 0) value = m.mutate(value);
  value.resize(std::min<size_t>(value.size(), 100000));  // the kernel's limit of one argument
  return {option, value};
}

struct Tally {
  std::map<Outcome, int> counts;
  int inputs = 0;
  std::vector<std::string> examples;  ///< the first findings, described
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Mutated inputs of every class against iastudio-cli, classed by how each run ended"};
  std::string cli, keep = "robustness-findings", output, root = IASTUDIO_SOURCE_DIR;
  int perClass = 200;
  unsigned seed = 1;
  double timeout = 30;
  app.add_option("--cli", cli, "the iastudio-cli to run (the sanitizer build's)")->required();
  app.add_option("--per-class", perClass, "inputs per class")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "seed of the mutations");
  app.add_option("--timeout", timeout, "seconds before a run counts as a hang")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--keep", keep, "folder for the inputs and stderr of findings");
  app.add_option("--output", output, "write the Markdown table here");
  app.add_option("--root", root, "the source tree (assets/, tests/fuzz/corpus/)");
  CLI11_PARSE(app, argc, argv);

  const fs::path work =
      fs::temp_directory_path() / ("iastudio-campaign-" + std::to_string(getpid()));
  fs::create_directories(work);
  fs::create_directories(keep);
  Mutator m(seed);
  auto seeds = [&](const fs::path& folder, const std::string& extension) {
    std::vector<std::string> texts;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == extension) texts.push_back(readFile(e.path()));
    if (texts.empty()) throw std::runtime_error("no seeds in " + folder.string());
    return texts;
  };
  const fs::path corpus = fs::path(root) / "tests" / "fuzz" / "corpus";
  const auto steps = seeds(fs::path(root) / "assets", ".step");
  const auto problems = seeds(corpus / "problem", ".json");
  const auto settings = seeds(corpus / "settings", ".json");
  const auto projects = seeds(corpus / "project", ".iaproj");

  std::map<std::string, Tally> tallies;
  const std::vector<std::string> classes{"STEP models", "problem files", "settings files",
                                         "projects", "option values"};
  const auto began = std::chrono::steady_clock::now();
  for (const std::string& kind : classes) {
    Tally& tally = tallies[kind];
    for (int i = 0; i < perClass; ++i) {
      const fs::path dir = work / "run";
      fs::remove_all(dir);
      fs::create_directories(dir);
      std::vector<std::string> args{cli};
      std::string input;
      fs::path file;
      if (kind == "STEP models") {
        input = m.mutate(steps[m.pick(steps.size())]);
        file = dir / "model.step";
        args.insert(args.end(), {m.pick(2) ? "info" : "solve", file.string(), "--time-limit", "5"});
      } else if (kind == "problem files") {
        input = m.mutate(problems[m.pick(problems.size())]);
        file = dir / "problem.json";
        args.insert(args.end(), {"solve-problem", file.string(), "--time-limit", "5", "--json"});
      } else if (kind == "settings files") {
        input = m.mutate(settings[m.pick(settings.size())]);
        file = dir / "settings.json";
        args.insert(args.end(),
                    {"solve", "example:l-block", "--settings", file.string(), "--time-limit", "5"});
      } else if (kind == "projects") {
        input = m.mutate(projects[m.pick(projects.size())]);
        file = dir / "project.iaproj";
        args.insert(args.end(), {"solve", "--project", file.string(), "--time-limit", "5"});
      } else {
        const auto [option, value] = optionValue(m);
        input = option + " " + value;
        args.insert(args.end(), {"solve", "example:l-block", option, value});
        if (option != "--time-limit") args.insert(args.end(), {"--time-limit", "5"});
      }
      if (!file.empty()) writeFile(file, input);
      std::string errors;
      const Outcome o = run(args, dir / "out", timeout, errors);
      ++tally.inputs;
      if (std::getenv("IASTUDIO_CAMPAIGN_VERBOSE"))  // each run's class and first stderr line
        std::cerr << kind << " " << i << " " << outcomeName(o) << ": "
                  << errors.substr(0, errors.find('\n')).substr(0, 200) << "\n";
      ++tally.counts[o];
      if (!right(o)) {
        const std::string name = kind.substr(0, kind.find(' ')) + "-" + std::to_string(i);
        writeFile(fs::path(keep) / (name + ".input"), input);
        writeFile(fs::path(keep) / (name + ".stderr"), errors);
        if (tally.examples.size() < 5)
          tally.examples.push_back(name + ": " + outcomeName(o) + ": " +
                                   errors.substr(0, errors.find('\n')).substr(0, 160));
      }
    }
    std::cerr << kind << ": " << tally.inputs << " inputs, " << tally.counts[Outcome::Accepted]
              << " ran, " << tally.counts[Outcome::Refused] << " refused\n";
  }
  fs::remove_all(work);
  std::ostringstream md;
  md << "| class | inputs |";
  for (Outcome o : kOutcomes) md << " " << outcomeName(o) << " |";
  md << "\n| --- | ---: |";
  for (size_t k = 0; k < std::size(kOutcomes); ++k) md << " ---: |";
  md << "\n";
  for (const std::string& kind : classes) {
    Tally& t = tallies[kind];
    md << "| " << kind << " | " << t.inputs << " |";
    for (Outcome o : kOutcomes) md << " " << t.counts[o] << " |";
    md << "\n";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  md << "\n"
     << perClass << " inputs a class, seed " << seed << ", timeout " << timeout << " s, "
     << static_cast<long>(seconds) << " s in all.\n";
  for (const std::string& kind : classes)
    for (const std::string& e : tallies[kind].examples) md << "\n- " << e;
  md << "\n";
  std::cout << md.str();
  if (!output.empty()) writeFile(output, md.str());
  int findings = 0;
  for (auto& [kind, t] : tallies)
    findings += t.inputs - t.counts[Outcome::Accepted] - t.counts[Outcome::Refused];
  return findings == 0 ? 0 : 1;
}
