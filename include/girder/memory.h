/* memory.h — allocation of large arrays backed by transparent huge pages.
 *
 * On this class of virtual machine a first touch of a 4 kB page costs about 12 us, so a
 * 200 MB Cholesky factor spends more time in page faults than in arithmetic. Blocks of at
 * least GDR_MEM_HUGE_MIN bytes are marked MADV_HUGEPAGE, which makes the kernel fault them in
 * 2 MB at a time: gdr_mem_alloc's are 2 MB aligned, gdr_mem_calloc's are calloc's (their whole
 * 2 MB pages marked) and left untouched, so that the zero pages are faulted in by the threads
 * that first write them rather than by a serial memset. Every pointer returned is
 * free()-compatible. */
#ifndef GIRDER_MEMORY_H
#define GIRDER_MEMORY_H

#include <stddef.h>

#define GDR_MEM_HUGE_MIN ((size_t)4 << 20) /* smallest block given huge pages [bytes] */

/* Process-wide malloc settings for large models: keep freed memory in the heap (no trimming,
 * mmap only above 32 MB), so that repeated large temporaries reuse pages already faulted in.
 * Called once by the CLI; a library user may call it too. */
void gdr_mem_tune(void);

void *gdr_mem_alloc(size_t bytes);
void *gdr_mem_calloc(size_t n, size_t size);
/* realloc that keeps large blocks on huge pages (copies when it has to move). */
void *gdr_mem_realloc(void *p, size_t bytes);

/* Allocations of gdr_mem_* that failed so far in this process. CHOLMOD allocates through them;
 * a library that quietly takes another path when an allocation fails (CHOLMOD's analysis tries
 * the next ordering) is caught by comparing the count before and after its call. */
long gdr_mem_failures(void);

#endif
