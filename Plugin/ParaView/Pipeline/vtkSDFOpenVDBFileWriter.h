/**
 * @class   vtkSDFOpenVDBFileWriter
 * @brief   vtkSDFOpenVDBWriter as a pipeline writer: writes the SDF its input carries
 *          as an OpenVDB narrow-band level set (.vdb).
 *
 * Input: data carrying an SDF in its field data (vtkSDFFieldData). Write() updates the
 * input (at the time the pipeline requests, e.g. ParaView's), reads its SDF at the
 * input's "SDFTime" and writes it with vtkSDFOpenVDBWriter (VoxelSize, HalfWidth,
 * GridName, Compression: 0 none, 1 zip, 2 blosc); errors are VTK errors and Write()
 * returns 0.
 *
 * Ranks: every process of the global controller (the MPI ranks of pvbatch or pvserver)
 * builds its slab of the leaves and rank 0 writes the file, equal to a one-rank file;
 * the write is collective, as ParaView runs writers on all ranks.
 *
 * ParaView: the "SDF OpenVDB level set" writer (*.vdb) of the SDF data
 * (Plugin/ParaView/SDFTrace/SDFFilters.xml). Built when OpenVDB is found.
 */
#ifndef vtkSDFOpenVDBFileWriter_h
#define vtkSDFOpenVDBFileWriter_h

#include "SDFTraceParaViewPipelineModule.h" // export macro
#include "vtkAlgorithm.h"

#include <string> // std::string

class SDFTRACEPARAVIEWPIPELINE_EXPORT vtkSDFOpenVDBFileWriter : public vtkAlgorithm
{
public:
  static vtkSDFOpenVDBFileWriter* New();
  vtkTypeMacro(vtkSDFOpenVDBFileWriter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** As in vtkSDFOpenVDBWriter. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  vtkSetMacro(HalfWidth, double);
  vtkGetMacro(HalfWidth, double);
  vtkSetStdStringFromCharMacro(GridName);
  vtkGetCharFromStdStringMacro(GridName);
  vtkSetMacro(Compression, int);
  vtkGetMacro(Compression, int);
  ///@}

  ///@{
  /** Of the last write: the grid's leaves, and the leaves this rank built. */
  vtkGetMacro(LeafCount, vtkIdType);
  vtkGetMacro(LocalLeafCount, vtkIdType);
  ///@}

  /** Writes the file; 1 on success, 0 (with an error) on failure. */
  int Write();

protected:
  vtkSDFOpenVDBFileWriter();
  ~vtkSDFOpenVDBFileWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  double VoxelSize = 0.05;
  double HalfWidth = 3.0;
  std::string GridName = "sdf";
  int Compression = 1;
  int Written = 0;
  vtkIdType LeafCount = 0;
  vtkIdType LocalLeafCount = 0;

private:
  vtkSDFOpenVDBFileWriter(const vtkSDFOpenVDBFileWriter&) = delete;
  void operator=(const vtkSDFOpenVDBFileWriter&) = delete;
};

#endif
