// SPDX-License-Identifier: GPL-3.0-or-later
// Two independent pieces of work at once on two cores (the OMT's paired
// trial steps, the face-area refinement's two halves), and the number of
// hardware threads.
#ifndef OMTParam_Core_Threads_h
#define OMTParam_Core_Threads_h

#include <algorithm>
#include <system_error>
#include <thread>

namespace omtparam
{

/// std::thread::hardware_concurrency(), at least 1, read once: each call
/// reads the system's CPU list (~6 us here), and the transport asks at every
/// power diagram and Newton step.
inline unsigned HardwareThreads()
{
  static const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  return threads;
}

/// Runs first() on this thread and, when atOnce, second() on a new thread at
/// the same time; otherwise, or where no thread can be made, second() after
/// first(). Both have returned when this returns. The two must not share
/// what either writes.
template <class First, class Second>
void RunPair(bool atOnce, const First& first, const Second& second)
{
  std::thread other;
  if (atOnce)
  {
    try
    {
      other = std::thread(second);
    }
    catch (const std::system_error&)
    {
      // No thread to be had: in turn below.
    }
  }
  first();
  if (other.joinable())
  {
    other.join();
  }
  else
  {
    second();
  }
}

} // namespace omtparam

#endif
