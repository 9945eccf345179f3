// Golden diagnostic tests, one folder per case, the way compilers keep them:
//
//   tests/diagnostics/<case>/input.kb         the KB
//   tests/diagnostics/<case>/args             tinoc's arguments after input.kb
//                                             ($OUT: a fresh output directory)
//   tests/diagnostics/<case>/expected.stderr  what tinoc prints on standard error
//   tests/diagnostics/<case>/expected.code    its exit code
//   tests/diagnostics/<case>/expected.stdout  (optional) what it prints on standard
//                                             output, for --explain and --dump-after;
//                                             `touch` it before blessing a new case
//
// tinoc runs in the case's folder, so locations read `input.kb:3:7`. With
// TINO_BLESS=1 the expected files are rewritten from what tinoc prints
// instead (scripts/bless-diagnostics.sh), for a human to review in the diff.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/files.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE_MESSAGE(out, "cannot write " << path);
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

void replace_all(std::string& text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// The time a plan took is the one thing of standard output that varies
// between runs: `time: 0.281 ms (...)` reads `time: * ms (...)`.
std::string without_times(std::string text) {
  for (std::size_t at = text.find("time: "); at != std::string::npos; at = text.find("time: ", at + 1)) {
    if (at > 0 && text[at - 1] != '\n') continue;
    const std::size_t end = text.find(" ms", at);
    if (end != std::string::npos && end < text.find('\n', at)) text.replace(at + 6, end - at - 6, "*");
  }
  return text;
}

}  // namespace

TEST_CASE("every golden diagnostic case prints what its expected.stderr says, with its exit code") {
  const fs::path root = fs::path(TINO_SOURCE_DIR) / "tests" / "diagnostics";
  const bool bless = std::getenv("TINO_BLESS") != nullptr;
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory() || !fs::exists(entry.path() / "input.kb")) continue;
    const fs::path dir = entry.path();
    const std::string name = dir.filename().string();
    CAPTURE(name);
    fs::path out = fs::temp_directory_path() / ("tino-golden-" + name);
    fs::remove_all(out);
    std::string args = fs::exists(dir / "args") ? trimmed(tino::test::read_file(dir / "args")) : "--check";
    replace_all(args, "$OUT", out.string());
    // Standard error is the output compared; standard output goes to a file,
    // compared only when the case has an expected.stdout.
    const fs::path stdout_path = fs::temp_directory_path() / ("tino-golden-" + name + ".stdout");
    tino::test::CommandResult run = tino::test::run_command(
        fmt::format("(cd '{}' && '{}' input.kb {} 2>&1 >'{}')", dir.string(), TINOC_PATH, args, stdout_path.string()));
    fs::remove_all(out);
    const bool compares_stdout = fs::exists(dir / "expected.stdout");
    const std::string printed = without_times(tino::test::read_file(stdout_path));
    fs::remove(stdout_path);
    if (bless) {
      write(dir / "expected.stderr", run.output);
      write(dir / "expected.code", fmt::format("{}\n", run.code));
      if (compares_stdout) write(dir / "expected.stdout", printed);
    } else {
      if (compares_stdout) {
        CHECK_MESSAGE(printed == tino::test::read_file(dir / "expected.stdout"),
                      name << ": standard output differs from expected.stdout:\n" << printed);
      }
      REQUIRE_MESSAGE(fs::exists(dir / "expected.stderr"), name << ": no expected.stderr; run scripts/bless-diagnostics.sh");
      CHECK_MESSAGE(run.output == tino::test::read_file(dir / "expected.stderr"),
                    name << ": standard error differs from expected.stderr:\n" << run.output);
      CHECK_MESSAGE(fmt::format("{}\n", run.code) == tino::test::read_file(dir / "expected.code"), name << ": exit code " << run.code);
    }
    ++cases;
  }
  CHECK(cases >= 10);
}
