// input_file.h -- the core reads files only through plat::file_open, so each
// fuzz input is written to a file of this process's own in /dev/shm first.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

inline const char *input_file(const char *ext, const unsigned char *data, size_t size)
{
    static char path[64];
    if (!path[0]) {
        snprintf(path, sizeof path, "/dev/shm/rc_fuzz_%d.%s", (int)getpid(), ext);
        atexit([] { unlink(path); });
    }
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, size, f) != size || fclose(f)) abort();
    return path;
}
