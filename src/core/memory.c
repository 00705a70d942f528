/* memory.c — huge-page backed allocation for large arrays (see memory.h for why): 2 MB aligned
 * posix_memalign plus madvise(MADV_HUGEPAGE); small blocks go to malloc unchanged. */
#define _DEFAULT_SOURCE /* madvise, malloc_usable_size */
#include "girder/memory.h"

#include <malloc.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#define GDR_MEM_ALIGN ((size_t)2 << 20)

/* Heap grown and marked for huge pages by gdr_mem_tune [bytes]: below the mmap threshold, so it
 * comes from the heap, and with the top pad it covers the small and medium blocks of a box40
 * run. */
#define GDR_MEM_HEAP_HUGE ((size_t)30 << 20)

void gdr_mem_tune(void)
{
  (void)mallopt(M_MMAP_THRESHOLD, 32 << 20); /* glibc's largest allowed value on 64-bit */
  (void)mallopt(M_TRIM_THRESHOLD, INT32_MAX);
  (void)mallopt(M_TOP_PAD, 64 << 20);
#ifdef MADV_HUGEPAGE
  /* The blocks below GDR_MEM_HUGE_MIN (sparse-matrix arrays, work vectors, element data) come
   * from malloc's heap on 4 kB pages, each first touch a fault (about 3 ms per MB here, against
   * 0.45 ms on huge pages). Grow the heap once, mark what it spans for huge pages and hand it
   * back: nothing is touched here, and the heap is never trimmed, so later blocks are carved
   * from huge-page memory. */
  char *p = malloc(GDR_MEM_HEAP_HUGE);
  if (p) {
    char *end = sbrk(0);
    uintptr_t a = ((uintptr_t)p + GDR_MEM_ALIGN - 1) & ~(uintptr_t)(GDR_MEM_ALIGN - 1);
    uintptr_t b = (uintptr_t)end & ~(uintptr_t)(GDR_MEM_ALIGN - 1);
    if (end != (char *)-1 && (uintptr_t)end > (uintptr_t)p && b > a) {
      (void)madvise((void *)a, b - a, MADV_HUGEPAGE); /* advisory */
    }
    free(p);
  }
#endif
}

static atomic_long failures; /* allocations of this module that returned NULL */

long gdr_mem_failures(void) { return atomic_load(&failures); }

static void *failed(void)
{
  atomic_fetch_add(&failures, 1);
  return NULL;
}

void *gdr_mem_alloc(size_t bytes)
{
  if (bytes < GDR_MEM_HUGE_MIN) {
    void *p = malloc(bytes > 0 ? bytes : 1);
    return p ? p : failed();
  }
  size_t len = (bytes + GDR_MEM_ALIGN - 1) / GDR_MEM_ALIGN * GDR_MEM_ALIGN;
  void *p = NULL;
  if (posix_memalign(&p, GDR_MEM_ALIGN, len) != 0) {
    return failed();
  }
#ifdef MADV_HUGEPAGE
  (void)madvise(p, len, MADV_HUGEPAGE); /* advisory: failure only costs speed */
#endif
  return p;
}

void *gdr_mem_calloc(size_t n, size_t size)
{
  if (size != 0 && n > SIZE_MAX / size) {
    return NULL;
  }
  size_t bytes = n * size;
  if (bytes < GDR_MEM_HUGE_MIN) {
    return calloc(n > 0 ? n : 1, size > 0 ? size : 1);
  }
  /* calloc, not gdr_mem_alloc and memset: a block above malloc's mmap threshold comes from a
   * fresh mapping, which calloc knows to be zero and does not touch, so each page is faulted in
   * (and zeroed by the kernel) by whichever thread first writes it, in parallel, and a page only
   * ever read is never backed. The whole 2 MB pages inside the block are marked for huge pages
   * before anything touches them. */
  void *p = calloc(n, size);
  if (!p) {
    return failed();
  }
#ifdef MADV_HUGEPAGE
  uintptr_t a = ((uintptr_t)p + GDR_MEM_ALIGN - 1) & ~(uintptr_t)(GDR_MEM_ALIGN - 1);
  uintptr_t b = ((uintptr_t)p + bytes) & ~(uintptr_t)(GDR_MEM_ALIGN - 1);
  if (b > a) {
    (void)madvise((void *)a, b - a, MADV_HUGEPAGE); /* advisory */
  }
#endif
  return p;
}

void *gdr_mem_realloc(void *p, size_t bytes)
{
  if (!p) {
    return gdr_mem_alloc(bytes);
  }
  if (bytes < GDR_MEM_HUGE_MIN) {
    void *q = realloc(p, bytes > 0 ? bytes : 1);
    return q ? q : failed();
  }
  size_t old = malloc_usable_size(p);
  if (old >= bytes) {
    return p;
  }
  void *q = gdr_mem_alloc(bytes);
  if (!q) {
    return NULL;
  }
  memcpy(q, p, old);
  free(p);
  return q;
}
