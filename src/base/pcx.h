// pcx.h -- ZSoft PCX version 5, 8 bits per pixel, one plane, RLE, with the
// 256-colour palette at the end: the format of RAYCASTR's textures, face
// frames and /SHOT screenshots.
//
// Both directions stream through Reader/Writer one scan line at a time, so
// no whole image is ever buffered (DOS memory is small).  Palettes are 768
// bytes of 8-bit RGB, as stored in the file; VGA DAC values are these >> 2.
// Errors are static strings such as "truncated RLE data"; nullptr means OK.
#pragma once
#include "base/reader.h"
#include "seg.h"

constexpr int PCX_MAX_W = 320, PCX_MAX_H = 200;

class PcxReader {
public:
    // Opens `name` and validates the 128-byte header: manufacturer 10, version 5,
    // encoding 1 (RLE), 8 bits per pixel, 1 plane, bytes_per_line even and >= width,
    // 1 <= width <= 320, 1 <= height <= 200. Fills *width / *height.
    const char *open(const char *name, u16 *width, u16 *height);
    // Next row: pixel x of `width` to row[x * step] (a texture's column-major
    // store, in DOS the segment FS is bound to); decodes bytes_per_line bytes.
    const char *read_row(u8 AUX *row, u16 step = 1);
    const char *read_palette(u8 *rgb); // after the last row (unread rows are skipped):
                                       // 0x0C then 768 bytes, 8-bit RGB; rgb == nullptr:
                                       // checked, not kept
    void close();

private:
    const char *header();
    const char *decode_line(u8 AUX *out, u16 step, u16 w); // w = 0: decode and discard
    const char *ended(const char *why) const;
    Reader in_;
    u16 width_ = 0, bytes_per_line_ = 0, rows_left_ = 0;
};

class PcxWriter {
public:
    const char *create(const char *name, u16 width, u16 height); // header (version 5, RLE, 8bpp,
                                                                 // 1 plane, bytes_per_line = width rounded up to even)
    void row(const u8 *pixels);                                  // RLE-encodes one row (runs never cross a row; a byte
                                                                 // >= 0xC0 always gets a count)
    const char *finish(const u8 *rgb); // 0x0C + 768-byte 8-bit palette, closes; reports write errors
private:
    void run(u8 value, u16 count);
    Writer out_;
    u16 width_ = 0, bytes_per_line_ = 0;
};
