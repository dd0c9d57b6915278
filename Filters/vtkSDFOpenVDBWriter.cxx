#include "vtkSDFOpenVDBWriter.h"

#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkSDFNode.h"
#include "vtkSDFOpenVDBPieces.h"
#include "vtkSDFSceneIO.h"

#include <openvdb/io/Archive.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <glm/glm.hpp>

#include <atomic>
#include <cerrno>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace
{
// io::File::write neither checks its stream nor flushes it to disk; Archive's own
// seekable write into a stream of ours lets both be checked.
class StreamArchive : public openvdb::io::Archive
{
public:
  void WriteTo(std::ostream& os, const openvdb::GridCPtrVec& grids, const openvdb::MetaMap& meta)
  {
    this->write(os, grids, /*seekable=*/true, meta);
  }
};

// The .vdb bytes of grid into os; false with why on an exception or a failed stream.
bool WriteArchive(
  openvdb::GridBase::ConstPtr grid, uint32_t flags, std::ostream& os, std::string& why)
{
  try
  {
    StreamArchive archive;
    archive.setCompression(flags);
    openvdb::MetaMap fileMeta;
    fileMeta.insertMeta("creator", openvdb::StringMetadata("SDFTrace"));
    archive.WriteTo(os, openvdb::GridCPtrVec{ grid }, fileMeta);
    os.flush();
  }
  catch (const std::exception& e)
  {
    why = e.what();
    return false;
  }
  if (!os)
  {
    why = errno ? std::strerror(errno) : "a write failed";
    return false;
  }
  return true;
}

// Writes beside target, checks every write, the close and fsync, then renames: readers
// never see a partial file and a failure keeps an old target. False with why.
bool WriteFileAtomically(
  openvdb::GridBase::ConstPtr grid, uint32_t flags, const std::string& target, std::string& why)
{
  const std::string tmp = target + ".tmp" + std::to_string(static_cast<long>(getpid()));
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os)
    {
      why = std::strerror(errno);
      return false;
    }
    errno = 0;
    if (WriteArchive(grid, flags, os, why))
    {
      os.close();
      if (!os)
      {
        why = errno ? std::strerror(errno) : "closing the file failed";
      }
    }
  }
  if (why.empty())
  {
    const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || fsync(fd) != 0)
    {
      why = std::strerror(errno);
    }
    if (fd >= 0)
    {
      ::close(fd);
    }
  }
  if (why.empty() && std::rename(tmp.c_str(), target.c_str()) != 0)
  {
    why = std::strerror(errno);
  }
  if (!why.empty())
  {
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}
}

vtkStandardNewMacro(vtkSDFOpenVDBWriter);
vtkCxxSetObjectMacro(vtkSDFOpenVDBWriter, SDF, vtkSDFNode);
vtkCxxSetObjectMacro(vtkSDFOpenVDBWriter, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
vtkSDFOpenVDBWriter::vtkSDFOpenVDBWriter()
{
  openvdb::initialize();
  // OpenVDB's own default: zip is never applied to level sets (see the header).
  this->Compression = IsBloscAvailable() ? BLOSC : ZIP;
}

vtkSDFOpenVDBWriter::~vtkSDFOpenVDBWriter()
{
  this->SetSDF(nullptr);
  this->SetFileName(nullptr);
  this->SetController(nullptr);
}

bool vtkSDFOpenVDBWriter::IsBloscAvailable()
{
  return openvdb::io::Archive::hasBloscCompression();
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBWriter::Write()
{
  using LeafT = openvdb::FloatTree::LeafNodeType;

  if (!this->SDF)
  {
    vtkErrorMacro(<< "No SDF to write: call SetSDF()");
    return 0;
  }
  if (!this->WriteToOutputString && (!this->FileName || !*this->FileName))
  {
    vtkErrorMacro(<< "No output file name: call SetFileName()");
    return 0;
  }
  if (!(this->VoxelSize > 0.0) || !std::isfinite(this->VoxelSize))
  {
    vtkErrorMacro(<< "The voxel size must be a positive number, got " << this->VoxelSize);
    return 0;
  }
  // OpenVDB's level-set tools need more than one voxel on each side of the surface.
  if (!(this->HalfWidth > 1.0) || !std::isfinite(this->HalfWidth))
  {
    vtkErrorMacro(<< "The half width must be more than 1 voxel, got " << this->HalfWidth);
    return 0;
  }
  if (this->GridName.empty())
  {
    vtkErrorMacro(<< "The grid name must not be empty");
    return 0;
  }
  if (this->Compression == BLOSC && !IsBloscAvailable())
  {
    vtkErrorMacro(<< "This OpenVDB was built without Blosc compression: use zip or none");
    return 0;
  }

  vtkSDFNode* sdf = this->SDF;
  std::string msg;
  if (!sdf->Validate(msg))
  {
    vtkErrorMacro(<< "Invalid SDF: " << msg);
    return 0;
  }
  sdf->SetTime(this->Time);
  sdf->Update();
  const double lipschitz = sdf->GetLipschitz();
  if (!(lipschitz > 0.0) || !std::isfinite(lipschitz))
  {
    vtkErrorMacro(<< "Invalid Lipschitz constant " << lipschitz);
    return 0;
  }
  double b[6];
  const bool hasRegion = this->Region[0] <= this->Region[1] && this->Region[2] <= this->Region[3] &&
    this->Region[4] <= this->Region[5];
  if (!sdf->ComputeBounds(b))
  {
    if (!hasRegion)
    {
      vtkErrorMacro(<< "The SDF is unbounded: set Region to the box to voxelize");
      return 0;
    }
    std::copy(this->Region, this->Region + 6, b);
  }
  else if (hasRegion)
  {
    for (int i = 0; i < 3; ++i)
    {
      b[2 * i] = std::max(b[2 * i], this->Region[2 * i]);
      b[2 * i + 1] = std::min(b[2 * i + 1], this->Region[2 * i + 1]);
    }
  }
  if (!(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5]))
  {
    vtkErrorMacro(<< "The region to voxelize is empty");
    return 0;
  }

  const auto start = std::chrono::steady_clock::now();
  const double h = this->VoxelSize;
  // The band rule of tools::createLevelSetSphere: active where |d| < halfWidth voxels;
  // background (and clamp) value halfWidth * voxelSize.
  const float background = static_cast<float>(this->HalfWidth * h);
  const double band = this->HalfWidth * h;

  // Leaf-aligned index box covering the bounds padded by the band (one voxel more for
  // rounding).
  openvdb::Coord lo;
  openvdb::Coord hi;
  double leaves[3];
  for (int i = 0; i < 3; ++i)
  {
    const double a = std::floor((b[2 * i] - band) / h) - 1.0;
    const double z = std::ceil((b[2 * i + 1] + band) / h) + 1.0;
    if (!(std::abs(a) < 1e9 && std::abs(z) < 1e9))
    {
      vtkErrorMacro(<< "The region spans too many voxels for voxel size " << h);
      return 0;
    }
    lo[i] = static_cast<int>(a) & ~7;
    hi[i] = static_cast<int>(z) & ~7;
    leaves[i] = (hi[i] - lo[i]) / 8 + 1;
    // The voxels are evaluated at float points and hold float values: a voxel size that
    // puts the box's voxels or the background beyond the float range would write a grid
    // of infinities.
    const double extentReach = std::max(std::abs(double(lo[i])), std::abs(double(hi[i]) + 8.0)) * h;
    if (!(extentReach < FLT_MAX) || !std::isfinite(background))
    {
      vtkErrorMacro(<< "The voxel size " << h << " is too large: the voxels' coordinates ("
                    << extentReach << ") or the band's background (" << band
                    << ") exceed the float range");
      return 0;
    }
  }
  const double candidates = leaves[0] * leaves[1] * leaves[2];
  if (candidates > this->MaximumCandidateLeaves)
  {
    vtkErrorMacro(<< "The region spans " << candidates << " leaf nodes at voxel size " << h
                  << ", more than MaximumCandidateLeaves (" << this->MaximumCandidateLeaves
                  << "): use a larger voxel size or a smaller Region");
    return 0;
  }
  const size_t nx = static_cast<size_t>(leaves[0]);
  const size_t ny = static_cast<size_t>(leaves[1]);
  const size_t count = static_cast<size_t>(candidates);
  // With several processes each builds a slab of the candidates; process 0 gathers the
  // leaves and finishes the grid (vtkSDFOpenVDBPieces.h).
  vtkMultiProcessController* controller =
    this->Controller && this->Controller->GetNumberOfProcesses() > 1 ? this->Controller : nullptr;
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  size_t first = 0;
  size_t last = count;
  if (controller)
  {
    sdftrace_vdb_pieces::Share(count, rank, controller->GetNumberOfProcesses(), first, last);
  }
  sdftrace_vdb_pieces::Outcome outcome(controller);

  // A leaf's farthest voxel centre lies 3.5 sqrt(3) voxels from the leaf's centre, an
  // octant's 1.5 sqrt(3) voxels from its own; the small margin absorbs the float
  // rounding of the evaluation.
  const double reach = 3.5 * std::sqrt(3.0) * h + band;
  const double octantReach = 1.5 * std::sqrt(3.0) * h + band;
  auto ruledOut = [&](const glm::vec3& p, double d, double r)
  { return std::abs(d) / lipschitz > r + 0.01 * h + 1e-6 * (std::abs(d) + glm::length(p)); };
  auto originOf = [&](size_t c)
  {
    return openvdb::Coord(lo[0] + 8 * static_cast<int>(c % nx),
      lo[1] + 8 * static_cast<int>((c / nx) % ny), lo[2] + 8 * static_cast<int>(c / (nx * ny)));
  };
  auto centreOf = [&](const openvdb::Coord& corner, double half)
  {
    return glm::vec3(static_cast<float>((corner[0] + half) * h),
      static_cast<float>((corner[1] + half) * h), static_cast<float>((corner[2] + half) * h));
  };
  using LeafList = std::vector<LeafT*>;
  tbb::enumerable_thread_specific<LeafList> built;
  std::atomic<vtkIdType> skipped(0);
  auto deleteBuilt = [&]()
  {
    for (LeafList& list : built)
    {
      for (LeafT* leaf : list)
      {
        delete leaf;
      }
      list.clear();
    }
  };
  try
  {
    tbb::parallel_for(tbb::blocked_range<size_t>(first, last, 16),
      [&](const auto& range)
      {
        LeafList& mine = built.local();
        vtkIdType localSkipped = 0;
        for (size_t c = range.begin(); c != range.end(); ++c)
        {
          const openvdb::Coord origin = originOf(c);
          const glm::vec3 centre = centreOf(origin, 3.5);
          if (ruledOut(centre, sdf->Evaluate(centre), reach))
          {
            ++localSkipped;
            continue;
          }
          // The same test on the leaf's eight 4^3 octants skips most of the voxels of a
          // leaf the surface only grazes; a skipped octant keeps its centre's sign.
          auto leaf = std::make_unique<LeafT>(origin, background, false);
          for (int octant = 0; octant < 8; ++octant)
          {
            const openvdb::Coord corner =
              origin.offsetBy((octant & 4) ? 4 : 0, (octant & 2) ? 4 : 0, (octant & 1) ? 4 : 0);
            const glm::vec3 mid = centreOf(corner, 1.5);
            const float dm = sdf->Evaluate(mid);
            if (ruledOut(mid, dm, octantReach))
            {
              for (openvdb::Index n = 0; n < 64 && dm < 0.0f; ++n)
              {
                leaf->setValueOff(corner.offsetBy(n >> 4, (n >> 2) & 3, n & 3), -background);
              }
              continue;
            }
            // The octant's 64 voxels go through the tree as one batch.
            glm::vec3 points[64];
            float values[64];
            for (openvdb::Index n = 0; n < 64; ++n)
            {
              const openvdb::Coord ijk = corner.offsetBy(n >> 4, (n >> 2) & 3, n & 3);
              points[n] = glm::vec3(static_cast<float>(ijk[0] * h), static_cast<float>(ijk[1] * h),
                static_cast<float>(ijk[2] * h));
            }
            sdf->EvaluateBatch(points, values, 64);
            for (openvdb::Index n = 0; n < 64; ++n)
            {
              const openvdb::Coord ijk = corner.offsetBy(n >> 4, (n >> 2) & 3, n & 3);
              const float d = values[n];
              const openvdb::Index offset = LeafT::coordToOffset(ijk);
              if (std::abs(d) < background)
              {
                leaf->setValueOn(offset, d);
              }
              else
              {
                leaf->setValueOff(offset, d > 0.0f ? background : -background);
              }
            }
          }
          if (!leaf->isEmpty())
          {
            mine.push_back(leaf.release());
          }
        }
        skipped += localSkipped;
      });
  }
  catch (const std::exception& e)
  {
    deleteBuilt();
    vtkErrorMacro(<< "Building the level set failed: " << e.what());
    if (controller && rank > 0)
    {
      sdftrace_vdb_pieces::SendLeaves(controller, false, 0, 0, {});
      outcome.Receive();
    }
    else if (controller)
    {
      // The others' leaves still arrive; drop them.
      for (int from = 1; from < controller->GetNumberOfProcesses(); ++from)
      {
        vtkIdType unused = 0;
        sdftrace_vdb_pieces::ReceiveLeaves(
          controller, from, background, unused, [](LeafT* leaf) { delete leaf; });
      }
    }
    return 0;
  }
  vtkIdType mine = 0;
  for (LeafList& list : built)
  {
    mine += static_cast<vtkIdType>(list.size());
  }
  this->LocalLeafCount = mine;
  if (controller && rank > 0)
  {
    std::vector<char> bytes;
    for (LeafList& list : built)
    {
      for (LeafT* leaf : list)
      {
        sdftrace_vdb_pieces::Pack(*leaf, bytes);
      }
    }
    deleteBuilt();
    sdftrace_vdb_pieces::SendLeaves(controller, true, mine, skipped, bytes);
    outcome.Receive();
    this->ActiveVoxelCount = outcome.Values[1];
    this->LeafCount = outcome.Values[2];
    this->SkippedLeafCount = outcome.Values[3];
    return static_cast<int>(outcome.Values[0]);
  }

  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(background);
  openvdb::FloatTree& tree = grid->tree();
  for (LeafList& list : built)
  {
    for (LeafT*& leaf : list)
    {
      tree.addLeaf(leaf); // the tree takes ownership
      leaf = nullptr;
    }
  }
  bool othersOk = true;
  for (int from = 1; controller && from < controller->GetNumberOfProcesses(); ++from)
  {
    vtkIdType theirs = 0;
    othersOk &= sdftrace_vdb_pieces::ReceiveLeaves(
      controller, from, background, theirs, [&](LeafT* leaf) { tree.addLeaf(leaf); });
    skipped += theirs;
  }
  if (!othersOk)
  {
    vtkErrorMacro(<< "Building the level set failed on another process");
    return 0;
  }
  // The flood fill signs the inactive tiles from the band's leaves; for a closed surface
  // inside the region it agrees with the SDF everywhere, and pruneLevelSet collapses the
  // uniform nodes. Where the region cuts the surface open (a clipped plane, say) a node
  // without leaves takes its first tile's sign, which may be wrong: each leaf-sized tile
  // whose sign differs from the SDF's at its centre gets the SDF's, and the exact
  // tools::prune keeps nodes of mixed sign.
  openvdb::tools::signedFloodFill(tree);
  tbb::enumerable_thread_specific<std::vector<std::pair<openvdb::Coord, bool>>> wrong;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 64),
    [&](const auto& range)
    {
      openvdb::FloatGrid::ConstAccessor acc = grid->getConstAccessor();
      auto& mine = wrong.local();
      for (size_t c = range.begin(); c != range.end(); ++c)
      {
        const openvdb::Coord origin = originOf(c);
        if (!acc.probeConstLeaf(origin))
        {
          const bool in = sdf->Evaluate(centreOf(origin, 3.5)) < 0.0f;
          if ((acc.getValue(origin) < 0.0f) != in)
          {
            mine.emplace_back(origin, in);
          }
        }
      }
    });
  bool repaired = false;
  for (const auto& list : wrong)
  {
    for (const auto& tile : list)
    {
      tree.addTile(1, tile.first, tile.second ? -background : background, false);
      repaired = true;
    }
  }
  if (repaired)
  {
    openvdb::tools::prune(tree);
  }
  else
  {
    openvdb::tools::pruneLevelSet(tree);
  }
  grid->setTransform(openvdb::math::Transform::createLinearTransform(h));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->setName(this->GridName);
  grid->setCreator("SDFTrace");
  grid->setSaveFloatAsHalf(false);
  grid->insertMeta("sdftrace:scene", openvdb::StringMetadata(vtkSDFSceneIO::WriteNode(sdf)));
  grid->insertMeta("sdftrace:lipschitz", openvdb::DoubleMetadata(lipschitz));
  grid->insertMeta("sdftrace:time", openvdb::DoubleMetadata(this->Time));
  grid->insertMeta("sdftrace:half_width", openvdb::DoubleMetadata(this->HalfWidth));
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  uint32_t flags = openvdb::io::COMPRESS_ACTIVE_MASK;
  flags |= this->Compression == ZIP ? openvdb::io::COMPRESS_ZIP : 0u;
  flags |= this->Compression == BLOSC ? openvdb::io::COMPRESS_BLOSC : 0u;
  std::string why;
  if (this->WriteToOutputString)
  {
    std::ostringstream os;
    this->OutputString.clear();
    if (WriteArchive(grid, flags, os, why))
    {
      this->OutputString = os.str();
    }
  }
  else
  {
    WriteFileAtomically(grid, flags, this->FileName, why);
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< "Cannot write "
                  << (this->WriteToOutputString ? "the output string" : this->FileName) << ": "
                  << why);
    return 0;
  }

  this->ActiveVoxelCount = static_cast<vtkIdType>(grid->activeVoxelCount());
  this->LeafCount = static_cast<vtkIdType>(tree.leafCount());
  this->SkippedLeafCount = skipped;
  this->BuildTime = seconds;
  outcome.Values[0] = 1;
  outcome.Values[1] = this->ActiveVoxelCount;
  outcome.Values[2] = this->LeafCount;
  outcome.Values[3] = this->SkippedLeafCount;
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFOpenVDBWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SDF: " << this->SDF << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "HalfWidth: " << this->HalfWidth << "\n";
  os << indent << "GridName: " << this->GridName << "\n";
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "Compression: "
     << (this->Compression == NONE     ? "none"
            : this->Compression == ZIP ? "zip"
                                       : "blosc")
     << "\n";
  os << indent << "Region: " << this->Region[0] << " " << this->Region[1] << " " << this->Region[2]
     << " " << this->Region[3] << " " << this->Region[4] << " " << this->Region[5] << "\n";
  os << indent << "MaximumCandidateLeaves: " << this->MaximumCandidateLeaves << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "WriteToOutputString: " << this->WriteToOutputString << "\n";
  os << indent << "ActiveVoxelCount: " << this->ActiveVoxelCount << "\n";
  os << indent << "LeafCount: " << this->LeafCount << "\n";
  os << indent << "LocalLeafCount: " << this->LocalLeafCount << "\n";
  os << indent << "SkippedLeafCount: " << this->SkippedLeafCount << "\n";
  os << indent << "BuildTime: " << this->BuildTime << "\n";
}
