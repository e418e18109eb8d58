// text.h -- printf-free formatting into a fixed buffer (no libc in DOS).
#pragma once
#include "types.h"

class Text {
public:
    Text &str(const char *s);
    Text &chr(char c);
    Text &printable(const char *s);                  // control bytes as \xNN
    Text &num(i64 v, int width = 0);                 // right-aligned
    Text &fixed(i64 v, int decimals, int width = 0); // v / 10^decimals
    Text &nl() { return chr('\n'); }
    const char *c_str() const { return buf_; }
    usize size() const { return len_; }
    void clear()
    {
        len_ = 0;
        buf_[0] = 0;
    }

private:
    char buf_[256] = {};
    usize len_ = 0;
};

// Parsing helpers shared by the command line and the scene reader.
bool parse_int(const char *&s, i32 *out);                   // [-]digits (stops at a '.')
bool parse_decimal(const char *&s, int decimals, i32 *out); // [-]d[.ddd], scaled
bool equal_nocase(const char *a, const char *b);
bool starts_nocase(const char *s, const char *prefix);
usize str_len(const char *s);
