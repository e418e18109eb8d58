// reader.h -- buffered sequential reading and writing of a file through the seam.
#pragma once
#include "platform.h"

class Reader {
public:
    ~Reader() { close(); }
    i32 open(const char *name); // 0, or a negative error (DOS devices refused)
    void close();
    int get() { return pos_ != len_ ? buf_[pos_++] : refill(); } // next byte, or -1 at end / error
    u16 skip(u16 n);                                             // passes n bytes; how many there were
    bool failed() const { return error_ < 0; }

private:
    friend class PcxReader; // decodes straight from buf_
    int refill();           // get() with the buffer used up
    i32 handle_ = -1, error_ = 0;
    u16 pos_ = 0, len_ = 0;
    u8 buf_[512];
};

// Writes go to a new temporary file in the target's directory; close()
// puts it in place only when every write and the close succeeded, so a
// failed write (disk full, write error) leaves the old file as it was.  The
// old file is renamed aside first, the temporary renamed to the target,
// then the old one deleted; a failed rename puts the old one back.  Every
// failure deletes the temporary; error_text() says which file holds what.
// A Writer destroyed or abandoned without a good close() deletes its
// temporary.  On the host a device or FIFO (/dev/full) is written directly.
class Writer {
public:
    ~Writer() { abandon(); }
    i32 create(const char *name); // 0, or a negative error
    void put(u8 b);
    void put16(u16 v)
    {
        put((u8)v);
        put((u8)(v >> 8));
    }
    bool close();   // false if anything failed (see error_text for the files)
    void abandon(); // drop what was written, delete the temporary
    i32 error() const { return error_; }
    const char *error_text() const; // file_error_text, and where the old contents are if not in place

private:
    void flush();
    i32 replace();                           // temp_ in place of target_, the old one kept until then
    char *temp_name(char *out, int i) const; // RCTMPnn.$$$ (nn = i) beside the target
    bool free_name(char *out) const;         // such a name that does not exist
    i32 handle_ = -1, error_ = 0;
    u16 len_ = 0;
    bool direct_ = false;
    usize dir_ = 0; // the length of the target's directory part
    char target_[80] = "", temp_[80] = "", left_[80] = "";
    u8 buf_[512];
};

// Every Writer still open abandons its temporary (the program is dying).
void abandon_writes();

// Why a file could not be opened, created or written, for messages.
const char *file_error_text(i32 err);

// The longest file name taken (DOS's path limit).
constexpr usize MAX_NAME = 64;

// Why `path` cannot name a file, or 0: a wildcard, a device name, longer
// than MAX_NAME, and under DOS (plat::short_names) a part with two dots or
// ending in a dot ("." and ".." are parts of a path, not names).
i32 file_name_error(const char *path);

// True if the last component of `path` (without extension, case-insensitive,
// a trailing ':' allowed) is a DOS device: CON, AUX, PRN, NUL, LPT1-4,
// COM1-4, CLOCK$.  DOS opens the device whatever the directory or extension.
bool is_device_name(const char *path);
