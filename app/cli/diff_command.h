// `rockfrac diff A.png B.png [--tolerance N] [--max-fraction F] [--diff-image OUT.png]`
#pragma once

namespace rockfrac::app {

// argv[0] is the word "diff" (or the program name); the images follow. Prints the
// statistics on stdout. Returns 0 when the images match within tolerance, 1 when they do
// not, 2 on bad input (bad arguments, a missing file, not a PNG, sizes that differ), with a
// message naming the file on stderr.
int diff_command(int argc, char** argv);

}  // namespace rockfrac::app
