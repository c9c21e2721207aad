// The exit codes of every hullscope command, and the one text that documents them (the end of
// every --help; the README's table says the same).
#pragma once

#include <iostream>
#include <string>

namespace hullscope::cli {

enum Exit : int {
    kDone = 0,       // done; also for inputs of lower dimension, which are answered
    kFailed = 1,     // --check or validate found a broken invariant, `diff` found the runs differ, an
                     // output could not be written, no OpenGL could draw, `reduce` was interrupted,
                     // or an internal error
    kUsage = 2,      // bad usage: the message names the option or argument; also `reduce`
                     // given an input that does not fail
    kBadInput = 3,   // the input cannot be read or is malformed (file:line or byte offset)
    kNoHull = 4,     // the points have no hull: none at all, or beyond the supported range
    kNoDisplay = 5,  // `view` found no display to open a window on
};

// Bad usage said the one way: "hullscope COMMAND: MESSAGE" on standard error; returns kUsage.
inline int usage_error(const char* command, const std::string& message) {
    std::cerr << "hullscope " << command << ": " << message << '\n';
    return kUsage;
}

constexpr const char* kExitCodesHelp = R"(Exit codes (the same for every command):
  0  done; also for coincident, collinear or coplanar input, whose lower-
     dimensional hull is written (one sentence on standard error says which)
  1  failed: --check or `validate` found a broken invariant, `diff` found the
     runs differ (a divergence or other final vertices), an output file or standard
     output could not be written (the message gives the system's reason), no
     OpenGL 3.3 context could be made, `reduce` was interrupted (the smallest
     failing set so far is written) or its result passed when checked again,
     or an internal error
  2  bad usage: an unknown subcommand or option, a missing argument, a value
     out of range (the message names the option); `reduce` given an input
     that does not fail
  3  the input cannot be read or is malformed: a missing or unreadable file,
     a line that is not what its format says, a non-finite coordinate, a
     count that does not match (the message names the file and the line, or
     for a binary file the byte offset); `view` also when the run it was
     asked for never opened
  4  no hull: no points, coordinates beyond the supported magnitude (1e-70 to
     1e+70), or a build that failed; `trace` still writes the trace
  5  `view` found no display to open a window on (`render` needs none))";

}  // namespace hullscope::cli
