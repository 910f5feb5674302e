// Every citation of the sources resolves inside the repository (issue 14, acceptance 4).
//
// The code once cited a specification outside the repository by its file name; the equations
// now live in docs/ (docs/engine.md, docs/materials.md, docs/specimen.md, ...), cited as
// "docs/engine.md §3.9" or "docs/specimen.md §1, §7". These tests read every source and
// scenario file of engine/, app/, render/, tests/, scenarios/, scripts/ and the generated
// docs/scenarios.md, and fail if the old file name is left anywhere or a "docs/X.md §N" names no
// page or no heading numbered N ("## 3. ...", "### 3.9 ...") of that page.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = ROCKFRAC_SOURCE_DIR;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text files the code's comments and strings live in.
std::vector<fs::path> cited_files() {
  std::vector<fs::path> files;
  const std::set<std::string> extensions = {".h", ".cpp", ".in", ".txt", ".toml", ".sh", ".py"};
  for (const char* folder : {"engine", "app", "render", "tests", "scenarios", "scripts"})
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / folder))
      if (entry.is_regular_file() && extensions.count(entry.path().extension().string()))
        files.push_back(entry.path());
  files.push_back(kRoot / "docs/scenarios.md");  // generated from app/config_schema.cpp
  return files;
}

// The section numbers of a docs page: "3.9" of "### 3.9 Time step", "1" of "### 1. The N1 ...".
std::set<std::string> section_numbers(const fs::path& page) {
  static const std::regex heading(R"(^#+\s+(\d+(?:\.\d+)*)\.?\s)");
  std::set<std::string> numbers;
  std::istringstream lines(read_text(page));
  std::string line;
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_search(line, m, heading)) numbers.insert(m[1]);
  return numbers;
}

int line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

TEST(Citations, NoneNamesTheSpecificationOutsideTheRepository) {
  const std::string old_name = std::string("physics") + ".md";  // not itself a citation
  int files = 0;
  for (const fs::path& file : cited_files()) {
    const std::string text = read_text(file);
    ++files;
    for (std::size_t at = text.find(old_name); at != std::string::npos;
         at = text.find(old_name, at + 1))
      ADD_FAILURE() << fs::relative(file, kRoot).string() << ":" << line_of(text, at) << " cites "
                    << old_name
                    << ", which is not in the repository: cite the section of docs/ that holds "
                       "the equation (docs/engine.md §N, docs/materials.md §N, ...)";
  }
  EXPECT_GT(files, 200);  // the walk found the tree
}

TEST(Citations, NameExistingSections) {
  // "docs/engine.md §3.9", "docs/specimen.md §1, §7", "docs/engine.md §5.1-§5.5"
  static const std::regex citation(R"(docs/([a-z_]+)\.md((?:(?:,|-|–| and)?\s*§\d+(?:\.\d+)*)+))");
  static const std::regex section(R"(§(\d+(?:\.\d+)*))");
  std::map<std::string, std::set<std::string>> pages;
  int checked = 0;
  for (const fs::path& file : cited_files()) {
    const std::string text = read_text(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), citation);
         it != std::sregex_iterator(); ++it) {
      const std::string page = "docs/" + (*it)[1].str() + ".md";
      const std::string where =
          fs::relative(file, kRoot).string() + ":" + std::to_string(line_of(text, it->position()));
      if (!fs::exists(kRoot / page)) {
        ADD_FAILURE() << where << " cites " << page << ", which does not exist";
        continue;
      }
      if (!pages.count(page)) pages[page] = section_numbers(kRoot / page);
      const std::string sections = (*it)[2].str();
      for (auto s = std::sregex_iterator(sections.begin(), sections.end(), section);
           s != std::sregex_iterator(); ++s) {
        ++checked;
        EXPECT_TRUE(pages[page].count((*s)[1].str()))
            << where << " cites " << page << " §" << (*s)[1].str()
            << ", but that page has no heading numbered " << (*s)[1].str();
      }
    }
  }
  EXPECT_GT(checked, 100);  // the code's citations were found
}

}  // namespace
