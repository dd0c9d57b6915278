#include "vtkSDFOpenVDBWriter.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkSDFAtomicFile.h"
#include "vtkSDFFieldData.h"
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
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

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

// Writes through a checked temporary file renamed onto target (vtkSDFAtomicFile):
// readers never see a partial file and a failure keeps an old target. False with why.
bool WriteFileAtomically(
  openvdb::GridBase::ConstPtr grid, uint32_t flags, const std::string& target, std::string& why)
{
  vtkSDFAtomicFile file;
  if (!file.Open(target) || !WriteArchive(grid, flags, file.GetStream(), why) || !file.Commit())
  {
    why = why.empty() ? file.GetError() : why;
    return false;
  }
  return true;
}
using LeafT = openvdb::FloatTree::LeafNodeType;
using LeafList = std::vector<LeafT*>;
}

// The narrow band of one Write(): the SDF, the leaf-aligned box of candidate leaves, this
// process's share of them, the leaves built and, on process 0, the grid.
struct vtkSDFOpenVDBWriter::Band
{
  vtkSDFNode* SDF = nullptr;
  double Time = 0.0;
  double Lipschitz = 1.0;
  double H = 0.0;          // the voxel size
  double Width = 0.0;      // the band's half width in world units
  float Background = 0.0f; // the same as a float: the clamp of the values
  openvdb::Coord Lo;       // the first candidate leaf's origin
  size_t NX = 0;           // candidate leaves along x and y
  size_t NY = 0;
  size_t Count = 0; // all candidate leaves
  size_t First = 0; // this process's share [First, Last)
  size_t Last = 0;
  vtkMultiProcessController* Controller = nullptr; // null with one process
  int Rank = 0;
  std::unique_ptr<sdftrace_vdb_pieces::Outcome> Result;
  tbb::enumerable_thread_specific<LeafList> Built;
  vtkIdType Skipped = 0;
  openvdb::FloatGrid::Ptr Grid;
  std::chrono::steady_clock::time_point Start; // of the build
  double Seconds = 0.0;                        // the build took

  ~Band() { this->DeleteBuilt(); }

  openvdb::Coord OriginOf(size_t c) const
  {
    return openvdb::Coord(this->Lo[0] + 8 * static_cast<int>(c % this->NX),
      this->Lo[1] + 8 * static_cast<int>((c / this->NX) % this->NY),
      this->Lo[2] + 8 * static_cast<int>(c / (this->NX * this->NY)));
  }
  glm::vec3 CentreOf(const openvdb::Coord& corner, double half) const
  {
    return glm::vec3(static_cast<float>((corner[0] + half) * this->H),
      static_cast<float>((corner[1] + half) * this->H),
      static_cast<float>((corner[2] + half) * this->H));
  }
  // Whether |d| at p proves that no voxel within r of p lies in the band; the small
  // margin absorbs the float rounding of the evaluation.
  bool RuledOut(const glm::vec3& p, double d, double r) const
  {
    return std::abs(d) / this->Lipschitz >
      r + 0.01 * this->H + 1e-6 * (std::abs(d) + glm::length(p));
  }
  vtkIdType CountBuilt()
  {
    vtkIdType n = 0;
    for (LeafList& list : this->Built)
    {
      n += static_cast<vtkIdType>(list.size());
    }
    return n;
  }
  void DeleteBuilt()
  {
    for (LeafList& list : this->Built)
    {
      for (LeafT* leaf : list)
      {
        delete leaf;
      }
      list.clear();
    }
  }
  void BuildLeaf(const openvdb::Coord& origin, LeafList& mine, vtkIdType& skipped) const;
};

// One candidate leaf: skipped when its centre value rules it out, else its octants are
// sampled (or signed from their centres) and a leaf with active voxels is kept.
void vtkSDFOpenVDBWriter::Band::BuildLeaf(
  const openvdb::Coord& origin, LeafList& mine, vtkIdType& skipped) const
{
  // A leaf's farthest voxel centre lies 3.5 sqrt(3) voxels from the leaf's centre, an
  // octant's 1.5 sqrt(3) voxels from its own.
  const double reach = 3.5 * std::sqrt(3.0) * this->H + this->Width;
  const double octantReach = 1.5 * std::sqrt(3.0) * this->H + this->Width;
  const glm::vec3 centre = this->CentreOf(origin, 3.5);
  if (this->RuledOut(centre, this->SDF->Evaluate(centre), reach))
  {
    ++skipped;
    return;
  }
  // The same test on the leaf's eight 4^3 octants skips most of the voxels of a leaf the
  // surface only grazes; a skipped octant keeps its centre's sign.
  const float background = this->Background;
  auto leaf = std::make_unique<LeafT>(origin, background, false);
  for (int octant = 0; octant < 8; ++octant)
  {
    const openvdb::Coord corner =
      origin.offsetBy((octant & 4) ? 4 : 0, (octant & 2) ? 4 : 0, (octant & 1) ? 4 : 0);
    const glm::vec3 mid = this->CentreOf(corner, 1.5);
    const float dm = this->SDF->Evaluate(mid);
    if (this->RuledOut(mid, dm, octantReach))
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
      points[n] = glm::vec3(static_cast<float>(ijk[0] * this->H),
        static_cast<float>(ijk[1] * this->H), static_cast<float>(ijk[2] * this->H));
    }
    this->SDF->EvaluateBatch(points, values, 64);
    for (openvdb::Index n = 0; n < 64; ++n)
    {
      const openvdb::Index offset =
        LeafT::coordToOffset(corner.offsetBy(n >> 4, (n >> 2) & 3, n & 3));
      const float d = values[n];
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

vtkStandardNewMacro(vtkSDFOpenVDBWriter);
vtkCxxSetObjectMacro(vtkSDFOpenVDBWriter, SDF, vtkSDFNode);
vtkCxxSetObjectMacro(vtkSDFOpenVDBWriter, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
vtkSDFOpenVDBWriter::vtkSDFOpenVDBWriter()
{
  openvdb::initialize();
  // OpenVDB's own default: zip is never applied to level sets (see the header).
  this->Compression = IsBloscAvailable() ? BLOSC : ZIP;
  // As VTK's parallel writers (vtkXMLPDataObjectWriter): the processes of pvbatch or
  // pvserver share the work; null in a program that runs no controller.
  this->SetController(vtkMultiProcessController::GetGlobalController());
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
vtkMTimeType vtkSDFOpenVDBWriter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->SDF)
  {
    t = std::max(t, this->SDF->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBWriter::Write()
{
  // Unlike vtkWriter::Write(), SetSDF() without an input is enough.
  this->Written = 0;
  if (!this->SDF && this->GetNumberOfInputConnections(0) < 1)
  {
    vtkErrorMacro(<< "No SDF to write: call SetSDF() or connect an input carrying one");
    return 0;
  }
  // Always write, even when nothing changed since the last call.
  this->Modified();
  this->DataRequested = false;
  this->UpdateWholeExtent();
  if (!this->DataRequested)
  {
    // The input failed here, so RequestData() never ran: the other processes still wait
    // to hear whether this one is ready.
    vtkErrorMacro(<< "Nothing written: the input failed to update");
    this->AllProcessesReady(false);
  }
  return this->Written;
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBWriter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  this->Written = 0;
  this->DataRequested = true;
  // SetSDF()'s tree at Time, else the one the input carries at its own time (the time
  // the pipeline asked the input for, e.g. ParaView's animation time).
  this->WriteNode = this->SDF;
  this->WriteNodeTime = this->Time;
  if (!this->WriteNode)
  {
    vtkDataObject* input = inputVector[0]->GetNumberOfInformationObjects() > 0
      ? vtkDataObject::GetData(inputVector[0], 0)
      : nullptr;
    vtkSDFFieldData::GetTime(input, this->WriteNodeTime);
    std::string error;
    this->WriteNode =
      vtk::TakeSmartPointer(vtkSDFFieldData::ReadNode(input, this->WriteNodeTime, error));
    if (!this->WriteNode)
    {
      // WriteData() still runs: with several processes it tells the others.
      vtkErrorMacro(<< "No SDF to write: " << error);
    }
  }
  this->InvokeEvent(vtkCommand::StartEvent, nullptr);
  this->WriteData();
  this->InvokeEvent(vtkCommand::EndEvent, nullptr);
  this->WriteNode = nullptr;
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFOpenVDBWriter::WriteData()
{
  Band band;
  band.SDF = this->WriteNode;
  band.Time = this->WriteNodeTime;
  double b[6];
  // The phases; with several processes those after PlaceBand are collective, and the
  // processes first agree that each of them got that far.
  const bool ready =
    band.SDF && this->CheckSettings() && this->ComputeRegion(band, b) && this->PlaceBand(b, band);
  if (!this->AllProcessesReady(ready))
  {
    this->Written = 0;
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  band.Result = std::make_unique<sdftrace_vdb_pieces::Outcome>(band.Controller);
  this->Written = this->BuildLeaves(band) && this->GatherLeaves(band) && this->FinishGrid(band) &&
      this->WriteGrid(band)
    ? 1
    : 0;
  if (band.Controller && band.Rank > 0)
  {
    // Process 0's status and statistics.
    band.Result->Receive();
    this->ActiveVoxelCount = band.Result->Values[1];
    this->LeafCount = band.Result->Values[2];
    this->SkippedLeafCount = band.Result->Values[3];
    this->Written = static_cast<int>(band.Result->Values[0]);
  }
  else if (band.Result && this->Written)
  {
    band.Result->Values[0] = 1;
    band.Result->Values[1] = this->ActiveVoxelCount;
    band.Result->Values[2] = this->LeafCount;
    band.Result->Values[3] = this->SkippedLeafCount;
  }
  if (!this->Written && this->GetErrorCode() == vtkErrorCode::NoError)
  {
    this->SetErrorCode(vtkErrorCode::UnknownError);
  }
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::CheckSettings()
{
  if (!this->WriteToOutputString && (!this->FileName || !*this->FileName))
  {
    vtkErrorMacro(<< "No output file name: call SetFileName()");
    return false;
  }
  if (!(this->VoxelSize > 0.0) || !std::isfinite(this->VoxelSize))
  {
    vtkErrorMacro(<< "The voxel size must be a positive number, got " << this->VoxelSize);
    return false;
  }
  // OpenVDB's level-set tools need more than one voxel on each side of the surface.
  if (!(this->HalfWidth > 1.0) || !std::isfinite(this->HalfWidth))
  {
    vtkErrorMacro(<< "The half width must be more than 1 voxel, got " << this->HalfWidth);
    return false;
  }
  if (this->GridName.empty())
  {
    vtkErrorMacro(<< "The grid name must not be empty");
    return false;
  }
  if (this->Compression == BLOSC && !IsBloscAvailable())
  {
    vtkErrorMacro(<< "This OpenVDB was built without Blosc compression: use zip or none");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::ComputeRegion(Band& band, double b[6])
{
  vtkSDFNode* sdf = band.SDF;
  std::string msg;
  if (!sdf->Validate(msg))
  {
    vtkErrorMacro(<< "Invalid SDF: " << msg);
    return false;
  }
  sdf->SetTime(band.Time);
  sdf->Update();
  band.Lipschitz = sdf->GetLipschitz();
  if (!(band.Lipschitz > 0.0) || !std::isfinite(band.Lipschitz))
  {
    vtkErrorMacro(<< "Invalid Lipschitz constant " << band.Lipschitz);
    return false;
  }
  const bool hasRegion = this->Region[0] <= this->Region[1] && this->Region[2] <= this->Region[3] &&
    this->Region[4] <= this->Region[5];
  if (!sdf->ComputeBounds(b))
  {
    if (!hasRegion)
    {
      vtkErrorMacro(<< "The SDF is unbounded: set Region to the box to voxelize");
      return false;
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
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::PlaceBand(const double b[6], Band& band)
{
  band.Start = std::chrono::steady_clock::now();
  const double h = this->VoxelSize;
  // The band rule of tools::createLevelSetSphere: active where |d| < halfWidth voxels;
  // background (and clamp) value halfWidth * voxelSize.
  band.H = h;
  band.Background = static_cast<float>(this->HalfWidth * h);
  band.Width = this->HalfWidth * h;
  // Leaf-aligned index box covering the bounds padded by the band (one voxel more for
  // rounding).
  double leaves[3];
  for (int i = 0; i < 3; ++i)
  {
    const double a = std::floor((b[2 * i] - band.Width) / h) - 1.0;
    const double z = std::ceil((b[2 * i + 1] + band.Width) / h) + 1.0;
    if (!(std::abs(a) < 1e9 && std::abs(z) < 1e9))
    {
      vtkErrorMacro(<< "The region spans too many voxels for voxel size " << h);
      return false;
    }
    band.Lo[i] = static_cast<int>(a) & ~7;
    const int hi = static_cast<int>(z) & ~7;
    leaves[i] = (hi - band.Lo[i]) / 8 + 1;
    // The voxels are evaluated at float points and hold float values: a voxel size that
    // puts the box's voxels or the background beyond the float range would write a grid
    // of infinities.
    const double extentReach =
      std::max(std::abs(double(band.Lo[i])), std::abs(double(hi) + 8.0)) * h;
    if (!(extentReach < FLT_MAX) || !std::isfinite(band.Background))
    {
      vtkErrorMacro(<< "The voxel size " << h << " is too large: the voxels' coordinates ("
                    << extentReach << ") or the band's background (" << band.Width
                    << ") exceed the float range");
      return false;
    }
  }
  const double candidates = leaves[0] * leaves[1] * leaves[2];
  if (candidates > this->MaximumCandidateLeaves)
  {
    vtkErrorMacro(<< "The region spans " << candidates << " leaf nodes at voxel size " << h
                  << ", more than MaximumCandidateLeaves (" << this->MaximumCandidateLeaves
                  << "): use a larger voxel size or a smaller Region");
    return false;
  }
  band.NX = static_cast<size_t>(leaves[0]);
  band.NY = static_cast<size_t>(leaves[1]);
  band.Count = static_cast<size_t>(candidates);
  // With several processes each builds a slab of the candidates; process 0 gathers the
  // leaves and finishes the grid (vtkSDFOpenVDBPieces.h).
  band.Controller =
    this->Controller && this->Controller->GetNumberOfProcesses() > 1 ? this->Controller : nullptr;
  band.Rank = band.Controller ? band.Controller->GetLocalProcessId() : 0;
  band.First = 0;
  band.Last = band.Count;
  if (band.Controller)
  {
    sdftrace_vdb_pieces::Share(
      band.Count, band.Rank, band.Controller->GetNumberOfProcesses(), band.First, band.Last);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::AllProcessesReady(bool ready)
{
  vtkMultiProcessController* c = this->Controller;
  if (!c || c->GetNumberOfProcesses() < 2)
  {
    return ready;
  }
  // The lowest process that failed (VTK_INT_MAX: none). Each process has reported its
  // own error; the others say which process stopped the write.
  const int mine = ready ? VTK_INT_MAX : c->GetLocalProcessId();
  int failed = VTK_INT_MAX;
  c->AllReduce(&mine, &failed, 1, vtkCommunicator::MIN_OP);
  if (failed != VTK_INT_MAX && ready)
  {
    vtkErrorMacro(<< "Nothing written: process " << failed << " of " << c->GetNumberOfProcesses()
                  << " could not start the write (see its error)");
  }
  return failed == VTK_INT_MAX;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::BuildLeaves(Band& band)
{
  std::atomic<vtkIdType> skipped(0);
  try
  {
    tbb::parallel_for(tbb::blocked_range<size_t>(band.First, band.Last, 16),
      [&](const auto& range)
      {
        LeafList& mine = band.Built.local();
        vtkIdType localSkipped = 0;
        for (size_t c = range.begin(); c != range.end(); ++c)
        {
          band.BuildLeaf(band.OriginOf(c), mine, localSkipped);
        }
        skipped += localSkipped;
      });
  }
  catch (const std::exception& e)
  {
    band.DeleteBuilt();
    vtkErrorMacro(<< "Building the level set failed: " << e.what());
    if (band.Controller && band.Rank > 0)
    {
      sdftrace_vdb_pieces::SendLeaves(band.Controller, false, 0, 0, {});
    }
    else if (band.Controller)
    {
      // The others' leaves still arrive; drop them.
      for (int from = 1; from < band.Controller->GetNumberOfProcesses(); ++from)
      {
        vtkIdType unused = 0;
        sdftrace_vdb_pieces::ReceiveLeaves(
          band.Controller, from, band.Background, unused, [](LeafT* leaf) { delete leaf; });
      }
    }
    return false;
  }
  band.Skipped = skipped;
  this->LocalLeafCount = band.CountBuilt();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::GatherLeaves(Band& band)
{
  if (band.Controller && band.Rank > 0)
  {
    std::vector<char> bytes;
    for (LeafList& list : band.Built)
    {
      for (LeafT* leaf : list)
      {
        sdftrace_vdb_pieces::Pack(*leaf, bytes);
      }
    }
    band.DeleteBuilt();
    sdftrace_vdb_pieces::SendLeaves(
      band.Controller, true, this->LocalLeafCount, band.Skipped, bytes);
    return false; // process 0 finishes the grid; WriteData() takes its outcome
  }
  band.Grid = openvdb::FloatGrid::create(band.Background);
  openvdb::FloatTree& tree = band.Grid->tree();
  for (LeafList& list : band.Built)
  {
    for (LeafT*& leaf : list)
    {
      tree.addLeaf(leaf); // the tree takes ownership
      leaf = nullptr;
    }
    list.clear();
  }
  bool othersOk = true;
  for (int from = 1; band.Controller && from < band.Controller->GetNumberOfProcesses(); ++from)
  {
    vtkIdType theirs = 0;
    othersOk &= sdftrace_vdb_pieces::ReceiveLeaves(
      band.Controller, from, band.Background, theirs, [&](LeafT* leaf) { tree.addLeaf(leaf); });
    band.Skipped += theirs;
  }
  if (!othersOk)
  {
    vtkErrorMacro(<< "Building the level set failed on another process");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::FinishGrid(Band& band)
{
  openvdb::FloatGrid::Ptr grid = band.Grid;
  openvdb::FloatTree& tree = grid->tree();
  // The flood fill signs the inactive tiles from the band's leaves; for a closed surface
  // inside the region it agrees with the SDF everywhere, and pruneLevelSet collapses the
  // uniform nodes. Where the region cuts the surface open (a clipped plane, say) a node
  // without leaves takes its first tile's sign, which may be wrong: each leaf-sized tile
  // whose sign differs from the SDF's at its centre gets the SDF's, and the exact
  // tools::prune keeps nodes of mixed sign.
  openvdb::tools::signedFloodFill(tree);
  tbb::enumerable_thread_specific<std::vector<std::pair<openvdb::Coord, bool>>> wrong;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, band.Count, 64),
    [&](const auto& range)
    {
      openvdb::FloatGrid::ConstAccessor acc = grid->getConstAccessor();
      auto& mine = wrong.local();
      for (size_t c = range.begin(); c != range.end(); ++c)
      {
        const openvdb::Coord origin = band.OriginOf(c);
        if (!acc.probeConstLeaf(origin))
        {
          const bool in = band.SDF->Evaluate(band.CentreOf(origin, 3.5)) < 0.0f;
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
      tree.addTile(1, tile.first, tile.second ? -band.Background : band.Background, false);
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
  grid->setTransform(openvdb::math::Transform::createLinearTransform(band.H));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->setName(this->GridName);
  grid->setCreator("SDFTrace");
  grid->setSaveFloatAsHalf(false);
  grid->insertMeta("sdftrace:scene", openvdb::StringMetadata(vtkSDFSceneIO::WriteNode(band.SDF)));
  grid->insertMeta("sdftrace:lipschitz", openvdb::DoubleMetadata(band.Lipschitz));
  grid->insertMeta("sdftrace:time", openvdb::DoubleMetadata(band.Time));
  grid->insertMeta("sdftrace:half_width", openvdb::DoubleMetadata(this->HalfWidth));
  band.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - band.Start).count();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBWriter::WriteGrid(Band& band)
{
  uint32_t flags = openvdb::io::COMPRESS_ACTIVE_MASK;
  flags |= this->Compression == ZIP ? openvdb::io::COMPRESS_ZIP : 0u;
  flags |= this->Compression == BLOSC ? openvdb::io::COMPRESS_BLOSC : 0u;
  std::string why;
  if (this->WriteToOutputString)
  {
    std::ostringstream os;
    this->OutputString.clear();
    if (WriteArchive(band.Grid, flags, os, why))
    {
      this->OutputString = os.str();
    }
  }
  else
  {
    WriteFileAtomically(band.Grid, flags, this->FileName, why);
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< "Cannot write "
                  << (this->WriteToOutputString ? "the output string" : this->FileName) << ": "
                  << why);
    return false;
  }
  this->ActiveVoxelCount = static_cast<vtkIdType>(band.Grid->activeVoxelCount());
  this->LeafCount = static_cast<vtkIdType>(band.Grid->tree().leafCount());
  this->SkippedLeafCount = band.Skipped;
  this->BuildTime = band.Seconds;
  return true;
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
