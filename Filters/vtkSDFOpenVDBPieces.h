/**
 * @file   vtkSDFOpenVDBPieces.h
 * @brief  Private helpers of vtkSDFOpenVDBWriter for runs over several processes: which
 *         candidate leaves a process builds, and the transfer of built leaves to
 *         process 0, which finishes and writes the grid.
 *
 * A leaf's voxels depend only on its origin and the SDF, never on which process built
 * it, so the leaves of all processes together are exactly the leaves of a one-process
 * run, and process 0's flood fill and pruning then give the same grid.
 *
 * Wire format of one process's leaves: a header of three vtkIdType (ok flag, number of
 * leaves, leaves skipped by the distance bound) and then per leaf its origin (3 int32),
 * its value mask (8 uint64) and its 512 float values.
 */
#ifndef vtkSDFOpenVDBPieces_h
#define vtkSDFOpenVDBPieces_h

#include "vtkMultiProcessController.h"

#include <openvdb/openvdb.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace sdftrace_vdb_pieces
{
using LeafT = openvdb::FloatTree::LeafNodeType;
constexpr int LeavesTag = 48231;
constexpr int HeaderTag = 48232;
constexpr size_t LeafBytes =
  3 * sizeof(int32_t) + LeafT::NUM_VALUES / 64 * sizeof(uint64_t) + LeafT::NUM_VALUES * sizeof(float);

/** Candidates [first, last) of process rank among ranks: consecutive runs of the
 * z-major candidate list, i.e. slabs along z. */
inline void Share(size_t count, int rank, int ranks, size_t& first, size_t& last)
{
  first = count * static_cast<size_t>(rank) / static_cast<size_t>(ranks);
  last = count * static_cast<size_t>(rank + 1) / static_cast<size_t>(ranks);
}

/** Appends leaf to bytes in the wire format. */
inline void Pack(const LeafT& leaf, std::vector<char>& bytes)
{
  const size_t at = bytes.size();
  bytes.resize(at + LeafBytes);
  char* p = bytes.data() + at;
  for (int i = 0; i < 3; ++i)
  {
    const int32_t c = leaf.origin()[i];
    std::memcpy(p, &c, sizeof(c));
    p += sizeof(c);
  }
  for (openvdb::Index w = 0; w < LeafT::NUM_VALUES / 64; ++w)
  {
    const uint64_t word = leaf.valueMask().getWord<uint64_t>(w);
    std::memcpy(p, &word, sizeof(word));
    p += sizeof(word);
  }
  for (openvdb::Index n = 0; n < LeafT::NUM_VALUES; ++n)
  {
    const float v = leaf.getValue(n);
    std::memcpy(p, &v, sizeof(v));
    p += sizeof(v);
  }
}

/** The leaf packed at p (LeafBytes long); the caller owns it. */
inline LeafT* Unpack(const char* p, float background)
{
  int32_t c[3];
  std::memcpy(c, p, sizeof(c));
  p += sizeof(c);
  auto* leaf = new LeafT(openvdb::Coord(c[0], c[1], c[2]), background, false);
  LeafT::NodeMaskType mask;
  for (openvdb::Index w = 0; w < LeafT::NUM_VALUES / 64; ++w)
  {
    std::memcpy(&mask.getWord<uint64_t>(w), p, sizeof(uint64_t));
    p += sizeof(uint64_t);
  }
  for (openvdb::Index n = 0; n < LeafT::NUM_VALUES; ++n)
  {
    float v;
    std::memcpy(&v, p, sizeof(v));
    p += sizeof(v);
    leaf->setValueOnly(n, v);
  }
  leaf->setValueMask(mask);
  return leaf;
}

// MPI counts are ints: large transfers go in chunks.
constexpr vtkIdType ChunkBytes = vtkIdType(1) << 28;

/** Sends bytes (with ok and skipped in the header) to process 0. */
inline void SendLeaves(
  vtkMultiProcessController* c, bool ok, vtkIdType leaves, vtkIdType skipped, const std::vector<char>& bytes)
{
  vtkIdType header[3] = { ok ? 1 : 0, ok ? leaves : 0, skipped };
  c->Send(header, 3, 0, HeaderTag);
  const vtkIdType total = ok ? static_cast<vtkIdType>(bytes.size()) : 0;
  for (vtkIdType at = 0; at < total; at += ChunkBytes)
  {
    c->Send(bytes.data() + at, std::min(ChunkBytes, total - at), 0, LeavesTag);
  }
}

/** Receives the leaves of process from and hands each to add(leaf); returns false
 * when that process failed to build its share. skipped gets its skipped count. */
template <typename Add>
inline bool ReceiveLeaves(
  vtkMultiProcessController* c, int from, float background, vtkIdType& skipped, Add&& add)
{
  vtkIdType header[3] = { 0, 0, 0 };
  c->Receive(header, 3, from, HeaderTag);
  skipped = header[2];
  std::vector<char> bytes(static_cast<size_t>(header[1]) * LeafBytes);
  const vtkIdType total = static_cast<vtkIdType>(bytes.size());
  for (vtkIdType at = 0; at < total; at += ChunkBytes)
  {
    c->Receive(bytes.data() + at, std::min(ChunkBytes, total - at), from, LeavesTag);
  }
  for (size_t at = 0; at < bytes.size(); at += LeafBytes)
  {
    add(Unpack(bytes.data() + at, background));
  }
  return header[0] != 0;
}

/**
 * Process 0's outcome of Write() (ok, active voxels, leaves, skipped leaves), sent to
 * every process when the guard goes out of scope, so that all processes return the same
 * status and statistics whichever way process 0 leaves Write().
 */
struct Outcome
{
  vtkMultiProcessController* Controller = nullptr;
  vtkIdType Values[4] = { 0, 0, 0, 0 };
  explicit Outcome(vtkMultiProcessController* c)
    : Controller(c)
  {
  }
  /** On processes other than 0: waits for process 0's outcome. */
  void Receive() { this->Controller->Broadcast(this->Values, 4, 0); }
  ~Outcome()
  {
    if (this->Controller && this->Controller->GetLocalProcessId() == 0)
    {
      this->Controller->Broadcast(this->Values, 4, 0);
    }
  }
  Outcome(const Outcome&) = delete;
  Outcome& operator=(const Outcome&) = delete;
};
}

#endif
