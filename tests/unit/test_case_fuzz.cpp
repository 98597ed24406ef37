// A mutation fuzz test of the case reader: every case file of the project, mutated at random (lines
// dropped or doubled, numbers replaced by zero, negatives, huge, NaN, strings; keys misspelt; text cut
// short; bytes inserted), must either load and build its scene or be rejected with a CaseError that
// names the file; any other exception or a crash (under ASan/UBSan) fails. Then `tpd check` on a sample
// of the rejected mutants must exit with 2.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_command.hpp"
#include "file_support.hpp"
#include "coupling/scene.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> case_files() {
  std::vector<fs::path> out;
  for (const char* dir : {"cases", "cases/paper2007", "cases/accuracy", "cases/hard", "tests/cases"})
    for (const auto& e : fs::directory_iterator(fs::path(TPD_SOURCE_DIR) / dir))
      if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// Replaces one number of the text (not in a comment line) by an odd value.
template <class Pick>
void replace_number(std::vector<std::string>& lines, Pick& pick) {
  static const std::regex number(R"((^|[=\[,{ ])(-?[0-9]+(\.[0-9]*)?([eE]-?[0-9]+)?)(?=[ ,\]}\n#]|$))");
  static const std::vector<std::string> values = {"0", "0.0", "-1", "-1.0e-3", "1e308", "-1e308", "1e-300", "nan",
                                                  "inf", "-inf", "\"x\"", "[]", "true", "[1.0, 2.0]", "{}", "3"};
  std::vector<std::pair<std::size_t, std::size_t>> spans;  // (line, position)
  for (std::size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].rfind("#", 0) == 0) continue;
    for (std::sregex_iterator it(lines[l].begin(), lines[l].end(), number), end; it != end; ++it)
      spans.emplace_back(l, static_cast<std::size_t>(it->position(2)));
  }
  if (spans.empty()) return;
  const auto [l, at] = spans[pick(spans.size())];
  std::smatch m;
  const std::string rest = lines[l].substr(at);
  std::regex_search(rest, m, std::regex(R"(-?[0-9]+(\.[0-9]*)?([eE]-?[0-9]+)?)"));
  lines[l] = lines[l].substr(0, at) + values[pick(values.size())] + rest.substr(static_cast<std::size_t>(m.length(0)));
}

// One random mutation of a case file's text.
std::string mutate(const std::string& text, std::mt19937_64& rng) {
  std::vector<std::string> lines = lines_of(text);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  switch (pick(7)) {
    case 0:  // replace one number
      replace_number(lines, pick);
      break;
    case 1:  // drop a line
      lines.erase(lines.begin() + static_cast<long>(pick(lines.size())));
      break;
    case 2: {  // double a line
      const std::size_t l = pick(lines.size());
      lines.insert(lines.begin() + static_cast<long>(l), lines[l]);
      break;
    }
    case 3: {  // misspell a key
      const std::size_t l = pick(lines.size());
      const auto eq = lines[l].find(" =");
      if (eq != std::string::npos && eq > 0) lines[l].insert(eq, "x");
      break;
    }
    case 4: {  // cut the text short
      const std::string all = joined(lines);
      return all.substr(0, pick(all.size()));
    }
    case 5: {  // insert a byte
      std::string all = joined(lines);
      const char bytes[] = {'"', '[', ']', '=', '\0', '\n', '#', '.', '\'', '\x80', '\xff', '{'};
      all.insert(all.begin() + static_cast<long>(pick(all.size())), bytes[pick(sizeof bytes)]);
      return all;
    }
    default: {  // change an effect list or a choice to something unknown
      const std::size_t l = pick(lines.size());
      const auto q = lines[l].find('"');
      if (q != std::string::npos) lines[l].insert(q + 1, "zz");
      break;
    }
  }
  return joined(lines);
}

enum class Outcome { accepted, rejected };

// Loads and builds; a CaseError is a rejection, anything else propagates and fails the test.
Outcome load(const std::string& text, const fs::path& as) {
  try {
    const io::Case c = io::parse_case(text, as.string(), {});
    const coupling::Scene scene = coupling::build_scene(c);
    (void)scene;
    return Outcome::accepted;
  } catch (const io::CaseError& e) {
    const std::string m = e.what();
    EXPECT_FALSE(m.empty());
    // Every message says where: the case file (file:line:col), or a file it names (frames).
    EXPECT_TRUE(m.find(as.filename().string()) != std::string::npos || m.find(".h5") != std::string::npos) << m;
    return Outcome::rejected;
  }
}

TEST(CaseFuzz, MutantsLoadOrAreRejectedWithAMessage) {
  std::mt19937_64 rng(20071);
  long accepted = 0, rejected = 0;
  std::vector<std::pair<fs::path, std::string>> sample;  // rejected mutants for the exit-code check
  for (const fs::path& file : case_files()) {
    const auto started = std::chrono::steady_clock::now();
    const std::string text = text_of(file);
    // The hard cases build slower scenes (fine lattices, mixtures): fewer mutants each.
    const int per_case = file.parent_path().filename() == "hard" ? 50 : 250;
    for (int k = 0; k < per_case; ++k) {
      const std::string mutant = mutate(text, rng);
      Outcome o = Outcome::rejected;
      try {
        o = load(mutant, file);
      } catch (const std::exception& e) {
        ADD_FAILURE() << file.filename() << " mutant " << k << " threw " << typeid(e).name() << ": " << e.what()
                      << "\n--- mutant ---\n" << mutant;
        continue;
      }
      (o == Outcome::accepted ? accepted : rejected) += 1;
      if (o == Outcome::rejected && k % 80 == 0) sample.emplace_back(file, mutant);
    }
    std::cout << file.filename().string() << ": "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() << " s\n";
  }
  std::cout << "mutants: " << accepted << " accepted, " << rejected << " rejected\n";
  EXPECT_GT(rejected, accepted / 4);  // the mutations do hit the checks

  // The command line: each sampled rejection exits with 2 and leaves no output folder.
  const fs::path dir = fs::temp_directory_path() / "tpd_case_fuzz_test";
  fs::remove_all(dir);
  int n = 0;
  for (const auto& [file, mutant] : sample) {
    fs::create_directories(dir);
    const fs::path copy = dir / (file.stem().string() + "_" + std::to_string(n++) + ".toml");
    {
      std::ofstream out(copy, std::ios::binary);
      out << mutant;
    }
    app::RunOptions o;
    o.case_file = copy.string();
    o.out_dir = (dir / "out").string();
    o.quiet = true;
    EXPECT_EQ(app::check_case(o), 2) << mutant;
    EXPECT_EQ(app::run_case(o), 2) << mutant;
    EXPECT_FALSE(fs::exists(dir / "out")) << mutant;
    fs::remove(copy);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpd::test
