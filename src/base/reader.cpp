// reader.cpp -- see reader.h.
#include "base/reader.h"
#include "base/text.h"

i32 Reader::open(const char *name)
{
    close();
    i32 bad = file_name_error(name);
    handle_ = bad ? bad : plat::file_open(name);
    error_ = handle_ < 0 ? handle_ : 0;
    pos_ = len_ = 0;
    return error_;
}

void Reader::close()
{
    if (handle_ >= 0) plat::file_close(handle_);
    handle_ = -1;
}

int Reader::refill()
{
    if (handle_ < 0) return -1;
    i32 n = plat::file_read(handle_, buf_, sizeof buf_);
    if (n <= 0) {
        if (n < 0) error_ = n;
        return -1;
    }
    pos_ = 1;
    len_ = (u16)n;
    return buf_[0];
}

u16 Reader::skip(u16 n)
{
    u16 done = 0;
    while (done < n) {
        if (pos_ == len_) {
            if (refill() < 0) break;
            ++done;
            continue;
        }
        u16 k = (u16)(len_ - pos_) < n - done ? (u16)(len_ - pos_) : (u16)(n - done);
        pos_ = (u16)(pos_ + k);
        done = (u16)(done + k);
    }
    return done;
}

namespace {
Writer *live[6]; // Writers with a handle open, for abandon_writes

void enlist(Writer *w, bool in)
{
    for (Writer *&slot : live)
        if (in ? !slot : slot == w) {
            slot = in ? w : nullptr;
            return;
        }
}

void copy(char *to, const char *from, usize n)
{
    for (usize i = 0; i < n; ++i) to[i] = from[i];
    to[n] = 0;
}
} // namespace

i32 Writer::create(const char *name)
{
    abandon();
    error_ = 0;
    len_ = 0;
    direct_ = false;
    left_[0] = 0;
    usize n = str_len(name);
    dir_ = 0;
    for (usize i = 0; i < n; ++i)
        if (name[i] == '/' || name[i] == '\\' || name[i] == ':') dir_ = i + 1;
    if (i32 bad = file_name_error(name)) return error_ = bad;
    if (n == dir_ || n + 13 > sizeof target_) return error_ = plat::ERR_PATH;
    copy(target_, name, n);
    i32 h;
    int kind = plat::file_kind(name);
    if (kind == plat::KIND_DIR) return error_ = plat::ERR_IS_DIR;
    if (kind == plat::KIND_READ_ONLY) return error_ = plat::ERR_READ_ONLY;
    if (kind == plat::KIND_DEVICE) {
        if (!plat::devices_writable()) return error_ = plat::ERR_DEVICE;
        h = plat::file_create(name);
        direct_ = true;
    } else {
        // RCTMPnn.$$$ beside the target: the rename later stays on one drive.
        h = plat::ERR_EXISTS;
        for (int i = 0; i < 100 && h == plat::ERR_EXISTS; ++i) h = plat::file_create_new(temp_name(temp_, i));
        if (h < 0) temp_[0] = 0;
        if (h == plat::ERR_EXISTS) h = plat::ERR_NO_TEMP;
    }
    if (h < 0) return error_ = h;
    handle_ = h;
    enlist(this, true);
    return 0;
}

void Writer::put(u8 b)
{
    buf_[len_++] = b;
    if (len_ == sizeof buf_) flush();
}

void Writer::flush()
{
    if (handle_ >= 0 && len_ && !error_) {
        i32 n = plat::file_write(handle_, buf_, len_);
        if (n != len_) error_ = n < 0 ? n : plat::ERR_FULL;
    }
    len_ = 0;
}

bool Writer::close()
{
    if (handle_ < 0) return error_ == 0;
    flush();
    i32 c = plat::file_close(handle_);
    handle_ = -1;
    enlist(this, false);
    // A close that writes the buffered tail (the host) may find the disk full.
    if (c < 0 && !error_) error_ = c == plat::ERR_FULL || c == plat::ERR_WRITE ? c : plat::ERR_CLOSE;
    if (!direct_) {
        if (!error_) error_ = replace();
        if (temp_[0]) plat::file_delete(temp_);
        temp_[0] = 0;
    }
    return error_ == 0;
}

// The old target is renamed aside before the temporary takes its name and
// deleted only after: at every step one of them holds a whole file.  When
// the old one cannot be put back or deleted, left_ names where it is.
i32 Writer::replace()
{
    char aside[80];
    bool old = plat::file_kind(target_) != plat::KIND_NONE;
    if (old) {
        if (!free_name(aside)) return plat::ERR_NO_TEMP;
        if (plat::file_rename(target_, aside) < 0) return plat::ERR_RENAME;
    }
    if (plat::file_rename(temp_, target_) < 0) {
        if (old && plat::file_rename(aside, target_) < 0) copy(left_, aside, str_len(aside));
        return plat::ERR_RENAME;
    }
    temp_[0] = 0;
    if (old && plat::file_delete(aside) < 0) {
        copy(left_, aside, str_len(aside));
        return plat::ERR_OLD_LEFT;
    }
    return 0;
}

char *Writer::temp_name(char *out, int i) const
{
    copy(out, target_, dir_);
    copy(out + dir_, "RCTMP00.$$$", 11);
    out[dir_ + 5] = (char)('0' + i / 10);
    out[dir_ + 6] = (char)('0' + i % 10);
    return out;
}

bool Writer::free_name(char *out) const
{
    for (int i = 0; i < 100; ++i)
        if (plat::file_kind(temp_name(out, i)) == plat::KIND_NONE) return true;
    return false;
}

const char *Writer::error_text() const
{
    static Text t;
    t.clear();
    t.str(file_error_text(error_));
    if (left_[0]) t.str("; its old contents are in ").str(left_);
    else if (error_ == plat::ERR_RENAME) t.str("; the old file is kept");
    return t.c_str();
}

void Writer::abandon()
{
    if (handle_ >= 0) {
        plat::file_close(handle_);
        handle_ = -1;
        enlist(this, false);
    }
    if (temp_[0]) plat::file_delete(temp_);
    temp_[0] = 0;
}

void abandon_writes()
{
    for (Writer *w : live)
        if (w) w->abandon();
}

const char *file_error_text(i32 err)
{
    switch (err) {
    case plat::ERR_NOT_FOUND: return "file not found";
    case plat::ERR_PATH: return "path not found";
    case plat::ERR_DENIED: return "access denied";
    case plat::ERR_DEVICE: return "is a device, not a file";
    case plat::ERR_IS_DIR: return "is a directory";
    case plat::ERR_FULL: return "disk full";
    case plat::ERR_WRITE_PROTECT: return "disk write-protected";
    case plat::ERR_NOT_READY: return "drive not ready";
    case plat::ERR_WRITE: return "write error";
    case plat::ERR_IO: return "input/output error";
    case plat::ERR_CRITICAL: return "disk error (no disk, not ready or write-protected)";
    case plat::ERR_WILDCARD: return "wildcards (* and ?) cannot name a file";
    case plat::ERR_DOTS: return "not a DOS file name (more than one dot)";
    case plat::ERR_END_DOT: return "not a DOS file name (ends in a dot)";
    case plat::ERR_LONG_NAME: return "file name longer than 64 characters";
    case plat::ERR_CLOSE: return "close failed; the file was not replaced";
    case plat::ERR_NO_TEMP: return "no temporary name free (RCTMP00.$$$ to RCTMP99.$$$ all exist)";
    case plat::ERR_DIR_FULL: return "directory full (no room for a new file)";
    case plat::ERR_READ_ONLY: return "file is read-only";
    case plat::ERR_RENAME: return "the new file could not be renamed into place";
    case plat::ERR_OLD_LEFT: return "written, but the old file could not be deleted";
    default: return "cannot be opened";
    }
}

// A part of a path: "." and ".." are fine, a name has at most one dot and
// does not end in one.
static i32 part_error(const char *p, usize n)
{
    if ((n == 1 && p[0] == '.') || (n == 2 && p[0] == '.' && p[1] == '.')) return 0;
    usize dots = 0;
    for (usize i = 0; i < n; ++i) dots += p[i] == '.';
    return n && p[n - 1] == '.' ? plat::ERR_END_DOT : dots > 1 ? plat::ERR_DOTS : 0;
}

i32 file_name_error(const char *path)
{
    usize n = str_len(path);
    if (n > MAX_NAME) return plat::ERR_LONG_NAME;
    for (usize i = 0; i < n; ++i)
        if (path[i] == '*' || path[i] == '?') return plat::ERR_WILDCARD;
    if (is_device_name(path)) return plat::ERR_DEVICE;
    if (!plat::short_names()) return 0;
    for (usize start = 0, i = 0; i <= n; ++i)
        if (i == n || path[i] == '/' || path[i] == '\\' || path[i] == ':') {
            if (i32 e = part_error(path + start, i - start)) return e;
            start = i + 1;
        }
    return 0;
}

bool is_device_name(const char *path)
{
    static const char *const devices[] = {"CON",  "AUX",  "PRN",  "NUL",  "LPT1", "LPT2",  "LPT3",
                                          "LPT4", "COM1", "COM2", "COM3", "COM4", "CLOCK$"};
    usize n = str_len(path);
    if (n && path[n - 1] == ':') --n; // CON: is CON
    usize base = 0;
    for (usize i = 0; i < n; ++i)
        if (path[i] == '/' || path[i] == '\\' || path[i] == ':') base = i + 1;
    usize end = base;
    while (end < n && path[end] != '.') ++end;
    char name[8];
    if (end - base >= sizeof name) return false;
    copy(name, path + base, end - base);
    for (const char *d : devices)
        if (equal_nocase(name, d)) return true;
    return false;
}
