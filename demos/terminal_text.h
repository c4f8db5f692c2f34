#pragma once
// Text from files and from the command line, made safe to print on a terminal. A body name, a
// scene description or a path can hold escape sequences that would recolour, retitle or clear the
// terminal, or bidirectional controls that reorder what is shown; everything `tumble` prints that
// it did not write itself goes through `printable`.

#include <string>
#include <string_view>

namespace tumble::demos {

/// `text` with every control character spelled out: C0 controls and DEL as \xNN (ESC is \x1b, a
/// line break \x0a), a backslash as \\, bytes that are not UTF-8 as \xNN, and the C1 controls and
/// Unicode's bidirectional overrides and isolates as \uNNNN. Printable UTF-8 stays as it is.
std::string printable(std::string_view text);

}  // namespace tumble::demos
