// main.cpp (DOS) -- splits the PSP command tail into arguments and runs the
// program with the 386 assembly routines.  Like everything else it reaches
// the machine through the platform seam (the PSP through AUX).
#include "game/game.h"
#include "platform.h"
#include "dos/asm.h"
#include "dos/pc.h"
#include "dos/routines.h"

static char tail[128];
static const char *argv_buf[66]; // a 126-character tail has at most 63 words

int dos_main()
{
    plat::bind_aux(Far{psp_seg, 0});
    const u8 AUX *psp = (const u8 AUX *)0;
    u8 n = psp[PSP_TAIL_LEN]; // tail length, then the text
    if (n > 126) n = 126;
    for (u8 i = 0; i < n; ++i) tail[i] = (char)psp[PSP_TAIL + i];
    tail[n] = 0;

    int argc = 0;
    argv_buf[argc++] = "RAYCASTR";
    for (char *p = tail; *p && argc < 65;) { // all of them: parse_options refuses more than 30
        while (*p == ' ' || *p == '\t') *p++ = 0;
        if (!*p) break;
        argv_buf[argc++] = p;
        while (*p && *p != ' ' && *p != '\t') ++p;
    }
    argv_buf[argc] = nullptr;
    return game_main(argc, argv_buf, ASM_ROUTINES);
}
