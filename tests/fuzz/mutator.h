// The mutation engine of rockfrac_fuzz: turns corpus entries into new inputs.
//
// No coverage feedback (the harness is built by g++ with the sanitizers, where libFuzzer is
// not available): each case starts from a random corpus entry and applies 1-8 random
// mutations: byte and bit edits, range deletion, duplication and insertion, splicing with
// another entry, dictionary tokens (keys, units, numbers at and past every limit), and
// long repetitions of a token (for the nesting, key-part and size limits). Deterministic
// for a given seed, so a run can be repeated case for case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace rockfrac::fuzz {

class Mutator {
 public:
  Mutator(std::uint64_t seed, std::vector<std::string> corpus, std::vector<std::string> dictionary,
          std::size_t max_length);

  // A new input derived from the corpus.
  std::string next();

 private:
  std::string splice(const std::string& base);
  void mutate_once(std::string& data);
  void edit_bytes(std::string& data);
  void edit_ranges(std::string& data);
  void insert_token(std::string& data);
  void repeat_token(std::string& data);
  std::size_t position(const std::string& data);  // 0 .. size, biased to line starts
  std::size_t below(std::size_t n);               // uniform in [0, n); 0 when n == 0
  const std::string& any_token();

  std::mt19937_64 random_;
  std::vector<std::string> corpus_;
  std::vector<std::string> dictionary_;
  std::size_t max_length_;
};

// Dictionary file: one token a line, written as a C-like string body (\n, \t, \\, \", \xHH);
// blank lines and lines starting with '#' are skipped.
std::vector<std::string> read_dictionary(const std::string& path);

}  // namespace rockfrac::fuzz
