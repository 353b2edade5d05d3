// SPDX-License-Identifier: GPL-3.0-or-later
#include "ProcessMemory.h"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace omtparam_io
{

void KeepFreedMemory()
{
#if defined(__GLIBC__)
  // Setting either threshold also stops glibc from adjusting both to the
  // sizes freed so far (its default, which starts at 128 KiB).
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#endif
}

} // namespace omtparam_io
