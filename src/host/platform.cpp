// platform.cpp (host) -- the seam of src/platform.h on a POSIX host: stdio
// files, malloc'd "segments", a 64000-byte array as video memory.  There is
// no keyboard or timer: the host build renders frames, it does not play.
#include "platform.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace plat {
namespace {
u8 video[320 * 200];
u8 palette[768];
FILE *files[64];

// errno -> the DOS error the same failure would give.
i32 error_of(int e)
{
    switch (e) {
    case ENOENT: return ERR_NOT_FOUND;
    case ENOTDIR:
    case ENAMETOOLONG: return ERR_PATH;
    case EACCES:
    case EPERM: return ERR_DENIED;
    case EROFS: return ERR_WRITE_PROTECT;
    case EISDIR: return ERR_IS_DIR;
    case EEXIST: return ERR_EXISTS;
    case ENOSPC:
    case EDQUOT: return ERR_FULL;
    case EFBIG:
    case EIO: return ERR_WRITE;
    default: return ERR_IO;
    }
}

i32 slot(FILE *f)
{
    if (!f) return error_of(errno);
    for (i32 h = 5; h < 64; ++h)
        if (!files[h]) {
            files[h] = f;
            return h;
        }
    fclose(f);
    return ERR_IO;
}
FILE *file(i32 h) { return h == 1 ? stdout : (h >= 0 && h < 64) ? files[h] : nullptr; }
} // namespace

void con_write(const char *s, usize n) { fwrite(s, 1, n, stdout); }

i32 file_open(const char *name)
{
    FILE *f = fopen(name, "rb");
    struct stat st;
    if (f && fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        return ERR_IS_DIR;
    }
    return slot(f);
}
i32 file_create(const char *name) { return slot(fopen(name, "wb")); }
i32 file_create_new(const char *name)
{
    int fd = open(name, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) return errno == ENOENT ? ERR_PATH : error_of(errno); // creating: the directory is missing
    FILE *f = fdopen(fd, "wb");
    if (!f) close(fd);
    return slot(f);
}
i32 file_read(i32 h, void *buf, u16 n)
{
    FILE *f = file(h);
    if (!f) return ERR_IO;
    size_t got = fread(buf, 1, n, f);
    return got == 0 && ferror(f) ? error_of(errno) : (i32)got;
}
i32 file_write(i32 h, const void *buf, u16 n)
{
    FILE *f = file(h);
    if (!f) return ERR_IO;
    size_t put = fwrite(buf, 1, n, f);
    return put < n ? error_of(errno) : (i32)put;
}
i32 file_close(i32 h)
{
    if (h < 5 || h >= 64 || !files[h]) return ERR_IO;
    int bad = ferror(files[h]);
    int closed = fclose(files[h]); // the buffered tail is written here
    files[h] = nullptr;
    return closed != 0 ? error_of(errno) : bad ? ERR_WRITE : 0;
}
i32 file_delete(const char *name) { return remove(name) == 0 ? 0 : error_of(errno); }
i32 file_rename(const char *from, const char *to) { return rename(from, to) == 0 ? 0 : error_of(errno); }
int file_kind(const char *name)
{
    struct stat st;
    if (stat(name, &st) != 0) return KIND_NONE;
    return S_ISREG(st.st_mode) ? KIND_FILE : S_ISDIR(st.st_mode) ? KIND_DIR : KIND_DEVICE;
}
bool devices_writable() { return true; }
bool short_names() { return false; }

// The blocks far_alloc gave out and far_free has not taken back.  DOS frees
// whatever a program still holds when it exits (/RESERVE's blocks are held
// to the end, game.cpp), and so do end() and die() here.
namespace {
std::vector<void *> held;

void free_held()
{
    for (void *p : held) free(p);
    held.clear();
}
} // namespace

bool far_alloc(u32 bytes, Far *out)
{
    if (bytes > 0x10000) return false;
    void *p = calloc(1, bytes);
    if (!p) return false;
    held.push_back(p);
    *out = Far{1, (uptr)p};
    return true;
}
void far_free(Far *f)
{
    auto it = std::find(held.begin(), held.end(), (void *)f->base);
    if (f->seg && it != held.end()) {
        held.erase(it);
        free((void *)f->base);
    }
    *f = Far{0, 0};
}
u32 free_kb() { return 0; }

bool video_open() { return true; }
void video_close() {}
Far video_mem() { return Far{0xA000, (uptr)video}; }
void set_palette(const u8 *rgb) { memcpy(palette, rgb, sizeof palette); }
void wait_retrace() {}
bool in_retrace() { return false; }
void bind_aux(Far) {}
void bind_frame(Far) {}

void input_open() {}
void input_close() {}
bool key_down(u8) { return false; }
bool key_hit(u8) { return false; }
bool break_requested() { return false; }
void timer_open() {}
void timer_close() {}
u32 ticks() { return 0; }
bool mouse_open() { return false; }
i32 mouse_motion() { return 0; }
u32 clock() { return 0; }

bool has_fpu() { return true; }
u16 fpu_double() { return 0; } // SSE2 doubles: IEEE double already
void fpu_restore(u16) {}
void begin() {}

void end()
{
    free_held();
    if (fflush(stdout) != 0 || ferror(stdout)) std::_Exit(4); // EXIT_WRITE: the report was lost
}

void die(const char *msg, int code)
{
    free_held();
    fprintf(stdout, "%s\n", msg);
    fflush(stdout);
    std::exit(code);
}

} // namespace plat
