/* raycastr.ld -- GNU ld script turning ELF32 objects (clang++ -m16,
 * nasm -t -f elf32) into a DOS MZ .EXE in the small model:
 *
 *   CS            -> .text  (<= 64 KB, IP = 0 is the start.asm stub)
 *   CS + __variants_paras -> .variants (<= 64 KB): the GenViews of
 *                    asm/cast.asm, asm/dda.asm, asm/fine.asm and
 *                    asm/float.asm and the overhead map
 *                    (src/render/overhead.cpp), called far from their near
 *                    entries in .text; the CPU fault handlers of
 *                    asm/start.asm and src/dos/fault.cpp, the vectors'
 *                    targets
 *   SS = DS = ES  -> DGROUP: null guard, .rodata, .data, .bss, stack
 *   int 21h/48h   -> every larger table, texture and buffer (src/dos/)
 *
 * DOS relocates the header's CS and SS itself, so the file needs no
 * relocation table.  Link as ELF (so --gc-sections works), then
 * `objcopy -O binary`: the .mzhdr section becomes the first 32 bytes.
 */
OUTPUT_ARCH(i386)
ENTRY(_start)

/* The deepest stack seen is 4248 bytes (the stack filled with a pattern at
 * entry, its untouched bottom found at exit, in DOSBox-X: /SHOT and /MAP
 * through save_screen_pcx; /BENCH, play, /P:*, the lit scenes, /VIEW and
 * the error exits 4088-4092); 5632 leaves 1384 bytes for the interrupt
 * handlers and the BIOS calls that run on it. */
STACK_SIZE = 0x1600;
MZ_HDR     = 0x20;                      /* header: 2 paragraphs            */

SECTIONS
{
  .mzhdr 0 : AT(0)
  {
    SHORT(0x5A4D)                       /* e_magic 'MZ'                     */
    SHORT(__mz_cblp)                    /* e_cblp: bytes in last page       */
    SHORT(__mz_cp)                      /* e_cp: 512-byte pages in file     */
    SHORT(0)                            /* e_crlc: no relocations           */
    SHORT(MZ_HDR / 16)                  /* e_cparhdr                        */
    SHORT(__mz_minalloc)                /* e_minalloc: bss + stack          */
    SHORT(0xFFFF)                       /* e_maxalloc (start.asm shrinks)   */
    SHORT(__mz_ss)                      /* e_ss, relative to load segment   */
    SHORT(__stack_top)                  /* e_sp                             */
    SHORT(0)                            /* e_csum                           */
    SHORT(_start)                       /* e_ip                             */
    SHORT(0)                            /* e_cs                             */
    SHORT(0x1C)                         /* e_lfarlc                         */
    SHORT(0)                            /* e_ovno                           */
    . = MZ_HDR;
  }

  .text 0 : AT(MZ_HDR)
  {
    KEEP(*(.startup))                   /* start.asm first: IP = 0          */
    *(.text.unlikely .text.*_unlikely .text.unlikely.*)
    *(.text.startup .text.startup.*)
    *(.text.hot .text.hot.*)
    *(.text .text.*)
    . = ALIGN(16);
  }
  __text_size = SIZEOF(.text);
  __variants_paras = __text_size / 16;  /* its segment, paragraphs from CS  */

  .variants 0 : AT(MZ_HDR + __text_size)
  {
    *(.variants)
    . = ALIGN(16);
  }
  __variants_size = SIZEOF(.variants);
  __code_size = __text_size + __variants_size;
  __mz_ss     = __code_size / 16;       /* DGROUP paragraph, after code     */

  .data 0 : AT(MZ_HDR + __code_size)
  {
    /* 16 bytes at DS:0 so that no object has the address nullptr */
    __null_guard = .;
    LONG(0x4C4C554E) LONG(0x4C4C554E) LONG(0x4C4C554E) LONG(0x4C4C554E)
    *(.rodata .rodata.*)
    *(.data.rel.ro .data.rel.ro.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    *(.data .data.*)
    . = ALIGN(16);
  }
  __data_size = SIZEOF(.data);

  .bss __data_size (NOLOAD) :
  {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(16);
    __bss_end = .;
    . += STACK_SIZE;
    __stack_top = .;
  }

  __file_size   = MZ_HDR + __code_size + __data_size;
  __mz_cblp     = __file_size % 512;
  __mz_cp       = (__file_size + 511) / 512;
  __mz_minalloc = (__stack_top - __data_size + 15) / 16;
  /* paragraphs from the PSP to the stack top, for int 21h/4Ah */
  __prog_paras  = 16 + __mz_ss + (__stack_top + 15) / 16;

  /DISCARD/ : { *(.comment) *(.note .note.*) *(.eh_frame .eh_frame_hdr)
                *(.gnu.attributes) *(.fini_array*) *(.dtors*) *(.llvm_addrsig) }
}

ASSERT(__text_size <= 0x10000, "code segment larger than 64 KB")
ASSERT(__variants_size <= 0x10000, "variants segment larger than 64 KB")
ASSERT(__stack_top <= 0xFFF0,  "DGROUP (data + bss + stack) larger than 64 KB")
ASSERT(_start == 0,            "start.asm must be first in .text")
