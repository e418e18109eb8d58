// pcx.cpp -- see pcx.h.
#include "base/pcx.h"

namespace {
// Offsets of the header fields this codec reads or writes (little endian).
enum : u16 {
    H_MANUFACTURER = 0,
    H_VERSION = 1,
    H_ENCODING = 2,
    H_BPP = 3,
    H_XMIN = 4,
    H_YMIN = 6,
    H_XMAX = 8,
    H_YMAX = 10,
    H_HDPI = 12,
    H_VDPI = 14,
    H_PLANES = 65,
    H_BYTES_PER_LINE = 66,
    H_PALETTE_INFO = 68,
    H_HSCREEN = 70,
    H_VSCREEN = 72,
    HEADER_SIZE = 128
};
constexpr u8 RLE_FLAG = 0xC0, RLE_COUNT = 0x3F, PALETTE_MARK = 0x0C;
constexpr u16 PALETTE_BYTES = 768;

u16 get16(const u8 *h, u16 at) { return (u16)(h[at] | h[at + 1] << 8); }
void put16(u8 *h, u16 at, u16 v)
{
    h[at] = (u8)v;
    h[at + 1] = (u8)(v >> 8);
}
} // namespace

// ---- reading ---------------------------------------------------------------

const char *PcxReader::open(const char *name, u16 *width, u16 *height)
{
    width_ = bytes_per_line_ = rows_left_ = 0;
    i32 err = in_.open(name);
    if (err) return file_error_text(err);
    const char *why = header();
    if (why) {
        close();
        return why;
    }
    *width = width_;
    *height = rows_left_;
    return nullptr;
}

const char *PcxReader::header()
{
    u8 h[HEADER_SIZE];
    for (u16 i = 0; i < HEADER_SIZE; ++i) {
        int b = in_.get();
        if (b < 0) return ended("truncated header");
        h[i] = (u8)b;
    }
    if (h[H_MANUFACTURER] != 10) return "not a PCX file";
    if (h[H_VERSION] != 5) return "not version 5";
    if (h[H_ENCODING] != 1) return "not RLE encoded";
    if (h[H_BPP] != 8) return "not 8 bits per pixel";
    if (h[H_PLANES] != 1) return "not 1 plane";
    i32 w = (i32)get16(h, H_XMAX) - get16(h, H_XMIN) + 1;
    i32 ht = (i32)get16(h, H_YMAX) - get16(h, H_YMIN) + 1;
    if (w < 1 || w > PCX_MAX_W) return "width not 1..320";
    if (ht < 1 || ht > PCX_MAX_H) return "height not 1..200";
    u16 bpl = get16(h, H_BYTES_PER_LINE);
    if (bpl < w || (bpl & 1)) return "bad bytes per line";
    width_ = (u16)w;
    rows_left_ = (u16)ht;
    bytes_per_line_ = bpl;
    return nullptr;
}

// A byte missing: the file ended, or reading it failed.
const char *PcxReader::ended(const char *why) const { return in_.failed() ? "read error" : why; }

const char *PcxReader::read_row(u8 AUX *row, u16 step)
{
    if (!rows_left_) return "no more rows";
    --rows_left_;
    return decode_line(row, step, width_);
}

// Runs must end inside the line: a lenient decoder would let a run spill
// into the next row, which hides broken writers.  Pixel x < w goes to
// out[x * step]; the rest (the pad byte, or w = 0) is decoded and dropped.
// The bytes come straight from the Reader's buffer: [p, end) is what is
// left of it, handed back before a refill and at the end.
const char *PcxReader::decode_line(u8 AUX *out, u16 step, u16 w)
{
    u16 left = bytes_per_line_, keep = w; // bytes of the line to come, pixels of them to store
    const u8 *p = in_.buf_ + in_.pos_, *end = in_.buf_ + in_.len_;
    auto next = [&]() -> int {
        if (p != end) return *p++;
        in_.pos_ = in_.len_;
        int b = in_.refill();
        p = in_.buf_ + in_.pos_;
        end = in_.buf_ + in_.len_;
        return b;
    };
    const char *why = nullptr;
    while (left) {
        int b = next();
        if (b < 0) {
            why = ended("truncated RLE data");
            break;
        }
        if ((b & RLE_FLAG) != RLE_FLAG) { // one pixel
            if (keep) *out = (u8)b, out += step, --keep;
            --left;
            continue;
        }
        u16 count = (u16)(b & RLE_COUNT);
        b = next();
        if (b < 0) {
            why = ended("truncated RLE data");
            break;
        }
        if (!count) {
            why = "RLE run of length 0";
            break;
        } // a file of them would be read to its end
        if (count > left) {
            why = "RLE run past end of line";
            break;
        }
        left = (u16)(left - count);
        u16 n = count < keep ? count : keep;
        keep = (u16)(keep - n);
        for (; n; --n, out += step) *out = (u8)b;
    }
    in_.pos_ = (u16)(p - in_.buf_);
    return why;
}

const char *PcxReader::read_palette(u8 *rgb)
{
    while (rows_left_) {
        --rows_left_;
        const char *why = decode_line(nullptr, 0, 0);
        if (why) return why;
    }
    int mark = in_.get();
    if (mark != PALETTE_MARK) return ended("no 256-colour palette");
    if (!rgb) return in_.skip(PALETTE_BYTES) == PALETTE_BYTES ? nullptr : ended("truncated palette");
    for (u16 i = 0; i < PALETTE_BYTES; ++i) {
        int b = in_.get();
        if (b < 0) return ended("truncated palette");
        rgb[i] = (u8)b;
    }
    return nullptr;
}

void PcxReader::close() { in_.close(); }

// ---- writing ---------------------------------------------------------------

const char *PcxWriter::create(const char *name, u16 width, u16 height)
{
    width_ = width;
    bytes_per_line_ = (u16)((width + 1) & ~1);
    i32 err = out_.create(name);
    if (err) return file_error_text(err);
    u8 h[HEADER_SIZE] = {};
    h[H_MANUFACTURER] = 10;
    h[H_VERSION] = 5;
    h[H_ENCODING] = 1;
    h[H_BPP] = 8;
    put16(h, H_XMAX, (u16)(width - 1));
    put16(h, H_YMAX, (u16)(height - 1));
    put16(h, H_HDPI, 72);
    put16(h, H_VDPI, 72);
    h[H_PLANES] = 1;
    put16(h, H_BYTES_PER_LINE, bytes_per_line_);
    put16(h, H_PALETTE_INFO, 1);    // colour
    put16(h, H_HSCREEN, PCX_MAX_W); // made for mode 13h
    put16(h, H_VSCREEN, PCX_MAX_H);
    for (u16 i = 0; i < HEADER_SIZE; ++i) out_.put(h[i]);
    return nullptr;
}

// The pad byte of an odd width is 0 and joins a run of zeros like any pixel.
void PcxWriter::row(const u8 *pixels)
{
    auto at = [&](u16 i) { return i < width_ ? pixels[i] : (u8)0; };
    u16 x = 0;
    while (x < bytes_per_line_) {
        u8 v = at(x);
        u16 n = 1;
        while (x + n < bytes_per_line_ && n < RLE_COUNT && at((u16)(x + n)) == v) ++n;
        run(v, n);
        x = (u16)(x + n);
    }
}

void PcxWriter::run(u8 value, u16 count)
{
    if (count > 1 || (value & RLE_FLAG) == RLE_FLAG) out_.put((u8)(RLE_FLAG | count));
    out_.put(value);
}

const char *PcxWriter::finish(const u8 *rgb)
{
    out_.put(PALETTE_MARK);
    for (u16 i = 0; i < PALETTE_BYTES; ++i) out_.put(rgb[i]);
    return out_.close() ? nullptr : out_.error_text();
}
