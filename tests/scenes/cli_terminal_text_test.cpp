// What `tumble` prints from files goes through printable(): nothing in it can drive a terminal.

#include <gtest/gtest.h>

#include <string>

#include "terminal_text.h"

namespace tumble::demos {
namespace {

// No byte that a terminal acts on: C0 controls, DEL, and the UTF-8 forms of the C1 controls.
bool holdsNoControl(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte == 0x7F) return false;
    if (byte == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      return false;
    }
  }
  return true;
}

TEST(CliTerminalText, SpellsOutEscapeSequencesAndControls) {
  EXPECT_EQ(printable("red\x1b[31mtext"), "red\\x1b[31mtext");
  EXPECT_EQ(printable("title\x1b]0;owned\x07"), "title\\x1b]0;owned\\x07");
  EXPECT_EQ(printable("two\nlines\r\tand\x7f"), "two\\x0alines\\x0d\\x09and\\x7f");
  EXPECT_EQ(printable(std::string("nul\0byte", 8)), "nul\\x00byte");
}

TEST(CliTerminalText, KeepsPrintableTextAndUtf8AsItIs) {
  for (const std::string text : {"crate 3", "tower/box_07.json", "caf\xc3\xa9", "\xe2\x82\xac 5",
                                 "\xf0\x9f\x8e\xb2 dice", ""}) {
    EXPECT_EQ(printable(text), text);
  }
}

TEST(CliTerminalText, EscapesBackslashSoThatEscapesAreUnambiguous) {
  EXPECT_EQ(printable("a\\x1b"), "a\\\\x1b");
  EXPECT_NE(printable("a\\x1b"), printable("a\x1b"));
}

TEST(CliTerminalText, SpellsOutC1ControlsAndBidirectionalOverrides) {
  EXPECT_EQ(printable("csi\xc2\x9b"
                      "2J"),
            "csi\\u009b2J");  // U+009B, CSI
  EXPECT_EQ(printable("abc\xe2\x80\xae"
                      "fed"),
            "abc\\u202efed");  // U+202E, right-to-left override
  EXPECT_EQ(printable("\xe2\x81\xa6x\xe2\x81\xa9"), "\\u2066x\\u2069");  // isolates
}

TEST(CliTerminalText, SpellsOutBytesThatAreNotUtf8) {
  EXPECT_EQ(printable("raw\x9b"
                      "2J"),
            "raw\\x9b2J");                                           // a lone 8-bit CSI
  EXPECT_EQ(printable("\xc3"), "\\xc3");                             // cut short
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a surrogate
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // beyond U+10FFFF
}

TEST(CliTerminalText, NoByteSequenceSurvivesAsAControl) {
  // Every pair of bytes, in front of and behind text: the output never holds a control.
  for (int a = 0; a < 256; ++a) {
    for (int b = 0; b < 256; ++b) {
      const std::string text = std::string("x") + char(a) + char(b) + "y";
      const std::string shown = printable(text);
      ASSERT_TRUE(holdsNoControl(shown)) << "bytes " << a << ", " << b << " -> " << shown;
    }
  }
}

}  // namespace
}  // namespace tumble::demos
