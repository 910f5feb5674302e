#include "tests/fuzz/mutator.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace rockfrac::fuzz {

namespace {

// Tokens every target gets besides its dictionary: numbers at and past the limits of
// integers and doubles, and the characters that make or break TOML structure.
const std::vector<std::string> kGenericTokens = {
    "0",     "-1",    "1",       "2147483647", "2147483648", "4294967296", "9223372036854775807",
    "1e9",   "1e308", "-1e308",  "1e-308",     "nan",        "inf",        "-inf",
    "\"",    "'",     "\"\"\"",  "'''",        "[",          "]",          "[[",
    "]]",    "{",     "}",       "=",          ".",          ",",          "#",
    "\n",    "\r\n",  "\\",      "\\u0000",    "\xff",       "\xc3\x28",   std::string(1, '\0'),
};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string unescape(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] != '\\' || i + 1 == line.size()) {
      out += line[i];
      continue;
    }
    const char c = line[++i];
    if (c == 'n') out += '\n';
    else if (c == 't') out += '\t';
    else if (c == 'r') out += '\r';
    else if (c == 'x' && i + 2 < line.size() && hex_digit(line[i + 1]) >= 0 &&
             hex_digit(line[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(line[i + 1]) * 16 + hex_digit(line[i + 2]));
      i += 2;
    } else out += c;  // \\ and \" and anything else: the character itself
  }
  return out;
}

}  // namespace

std::vector<std::string> read_dictionary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the dictionary");
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    tokens.push_back(unescape(line));
  }
  return tokens;
}

Mutator::Mutator(std::uint64_t seed, std::vector<std::string> corpus,
                 std::vector<std::string> dictionary, std::size_t max_length)
    : random_(seed),
      corpus_(std::move(corpus)),
      dictionary_(std::move(dictionary)),
      max_length_(max_length) {
  if (corpus_.empty()) corpus_.emplace_back();
  dictionary_.insert(dictionary_.end(), kGenericTokens.begin(), kGenericTokens.end());
}

std::size_t Mutator::below(std::size_t n) {
  return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
}

const std::string& Mutator::any_token() { return dictionary_[below(dictionary_.size())]; }

std::size_t Mutator::position(const std::string& data) {
  std::size_t at = below(data.size() + 1);
  if (below(2) == 0) {  // half the time: the start of that line, where keys and headers go
    while (at > 0 && data[at - 1] != '\n') --at;
  }
  return at;
}

std::string Mutator::next() {
  std::string data = corpus_[below(corpus_.size())];
  if (below(8) == 0) data = splice(data);
  const std::size_t mutations = 1 + below(8);
  for (std::size_t i = 0; i < mutations; ++i) mutate_once(data);
  if (data.size() > max_length_) data.resize(max_length_);
  return data;
}

// The head of one entry and the tail of another.
std::string Mutator::splice(const std::string& base) {
  const std::string& other = corpus_[below(corpus_.size())];
  return base.substr(0, below(base.size() + 1)) + other.substr(below(other.size() + 1));
}

void Mutator::mutate_once(std::string& data) {
  switch (below(10)) {
    case 0:
    case 1: edit_bytes(data); break;
    case 2:
    case 3: edit_ranges(data); break;
    case 4:
    case 5:
    case 6:
    case 7: insert_token(data); break;
    case 8: repeat_token(data); break;
    default: data = splice(data); break;
  }
}

// Flip a bit, set a random byte, or set a byte to an extreme (0x00, 0x7f, 0x80, 0xff).
void Mutator::edit_bytes(std::string& data) {
  if (data.empty()) {
    data += static_cast<char>(below(256));
    return;
  }
  const std::size_t at = below(data.size());
  static const unsigned char extremes[] = {0x00, 0x7f, 0x80, 0xff};
  switch (below(3)) {
    case 0: data[at] = static_cast<char>(data[at] ^ (1u << below(8))); break;
    case 1: data[at] = static_cast<char>(below(256)); break;
    default: data[at] = static_cast<char>(extremes[below(4)]); break;
  }
}

// Delete, duplicate or move a range of up to 64 bytes (or of a line).
void Mutator::edit_ranges(std::string& data) {
  if (data.empty()) return;
  const std::size_t from = below(data.size());
  const std::size_t length = 1 + below(std::min<std::size_t>(64, data.size() - from));
  const std::string piece = data.substr(from, length);
  switch (below(3)) {
    case 0: data.erase(from, length); break;
    case 1: data.insert(position(data), piece); break;
    default:
      data.erase(from, length);
      data.insert(position(data), piece);
      break;
  }
}

// A dictionary token inserted, or replacing a run of letters, digits and dots (a key or
// a number), so a value or a key is swapped for another of its kind or of none.
void Mutator::insert_token(std::string& data) {
  const std::string& token = any_token();
  std::size_t at = position(data);
  if (below(2) == 0 || at == data.size()) {
    data.insert(at, token);
    return;
  }
  const auto word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
  };
  std::size_t end = at;
  while (end < data.size() && word(data[end])) ++end;
  data.replace(at, std::max<std::size_t>(end - at, 1), token);
}

// One token repeated 2 to 100,000 times: deep nesting ("[" or "{"), long dotted keys
// (".a"), huge arrays ("1,"), long strings.
void Mutator::repeat_token(std::string& data) {
  static const std::vector<std::string> structural = {"[", "{", ".a", "a.", "1,", "[1,", "{a=",
                                                      "\"", "x", "\n", "include = [\"a\"]\n"};
  const std::string& token = below(2) == 0 ? structural[below(structural.size())] : any_token();
  const std::size_t limit = std::max<std::size_t>(1, max_length_ / std::max<std::size_t>(1, token.size()));
  const std::size_t scale = 1 + below(5);  // 10^1 .. 10^5
  std::size_t count = 1;
  for (std::size_t i = 0; i < scale; ++i) count *= 10;
  count = std::min(limit, 2 + below(count));
  std::string run;
  run.reserve(count * token.size());
  for (std::size_t i = 0; i < count; ++i) run += token;
  data.insert(position(data), run);
}

}  // namespace rockfrac::fuzz
