// SPDX-License-Identifier: GPL-3.0-or-later
// Allocator settings for the programs (the command-line tool and the
// benchmarks), not for the library: a library must not change how its host
// process allocates.
#ifndef OMTParam_ProcessMemory_h
#define OMTParam_ProcessMemory_h

namespace omtparam_io
{

/// Has glibc keep the memory the process frees for its next allocations
/// instead of giving it back to the system: blocks up to 32 MiB come from
/// the heap (M_MMAP_THRESHOLD) and the heap is not trimmed
/// (M_TRIM_THRESHOLD). The solvers allocate and free the same large buffers
/// at every Newton step, and every page the system hands out again is a
/// page fault (~9 us per 4 KiB page on the development machine). Measured
/// end to end: amoeba_annulus, colon_splenic, lion_face_5holes and hand_disk
/// 4-8 % faster. The process keeps its peak memory until it exits. Other
/// hosts (ParaView, pvpython) get the same with the environment variable
/// GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=4294967296.
/// Does nothing where the C library is not glibc.
void KeepFreedMemory();

} // namespace omtparam_io

#endif
