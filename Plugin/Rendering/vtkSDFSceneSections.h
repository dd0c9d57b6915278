/**
 * @file   vtkSDFSceneSections.h
 * @brief  The tables of the scene file's world sections (private to SDFTrace::Rendering):
 *         camera -> vtkCamera, one light -> vtkLight, material -> vtkProperty, coloring ->
 *         vtkSDFMapper, render -> RenderSettings, one prop -> PropParameters.
 *
 * Each table lists its keys in the order a scene file writes them, with the ranges of
 * docs/scene-format.md; reading a section sets the keys it gives on a target that holds
 * the defaults. Input: a target object. Output: the section read into it
 * (SectionReader::ReadSection) or written from it (WriteSection).
 * Example: vtkSDFSceneImporter.cxx, vtkSDFSceneExporter.cxx
 */
#ifndef vtkSDFSceneSections_h
#define vtkSDFSceneSections_h

#include "vtkSDFSceneFields.h"

#include <string>

class vtkCamera;
class vtkLight;
class vtkProperty;
class vtkSDFMapper;

namespace vtkSDFSceneFields
{
/**
 * The "render" section's target: the tracing settings live on the SDF mapper, the rest
 * goes to the render window and the renderer. The defaults are the format's.
 */
struct RenderSettings
{
  vtkSDFMapper* Mapper = nullptr;
  int Size[2] = { 800, 600 };
  double Background[3] = { 0.32, 0.34, 0.43 };
  bool ShadowMaps = false;
  bool LightKit = false;
};

/** Prop types, in the order of PropTypeSpec()'s names. */
enum PropType
{
  PLANE_PROP = 0,
  SPHERE_PROP = 1,
  CUBE_PROP = 2,
  CYLINDER_PROP = 3,
  FILE_PROP = 4
};

/** What one "props" item describes; the importer turns it into a source and an actor. */
struct PropParameters
{
  int Type = SPHERE_PROP;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 0.0, 1.0, 0.0 };
  double Size[3] = { 1.0, 1.0, 1.0 };
  double Radius = 0.5;
  double Height = 1.0;
  int Resolution = 32; // a plane's default is 1 (one quad)
  std::string Path;
  double Color[3] = { 1.0, 1.0, 1.0 };
  double Opacity = 1.0;
};

const Section<vtkCamera>& CameraSection();
const Section<vtkLight>& LightSection();
const Section<vtkProperty>& MaterialSection();
const Section<vtkSDFMapper>& ColoringSection();
const Section<RenderSettings>& RenderSection();
/** The section of one prop type (PropType). */
const Section<PropParameters>& PropSection(int type);
/** A prop's "type" key. */
const Spec& PropTypeSpec();
}

#endif
