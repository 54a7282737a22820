// A 5x7 bitmap font for ASCII 32..126: five column bytes a glyph, bit 0 the
// top row (the classic HD44780-style table, written out here so no font
// files are needed).
#pragma once
#include <cstdint>

namespace ice::render {
extern const std::uint8_t font5x7[95][5];
}
