/**
 * @class   vtkSDFDefaultScene
 * @brief   The default sample scene, embedded in the library.
 *
 * Output: GetJSON() gives the scene file text, CreateScene() a new vtkSDFScene read from
 * it. The scene: the union of a sphere (r = 3) lifted 5 along Y and a twist about Y
 * (rate sin(4t)/10) of a rounded box 3 x 20 x 3 (rounding 0.5) joined with a blend
 * (factor sin(t)*0.5+0.5) of a rounded box 6 x 3 x 3 and a torus (5, 3); a polydata
 * ground plane under it and a polydata sphere half inside the blend, a camera that
 * frames it all, a light kit and a scene light with shadows and ambient occlusion.
 *
 * The text is Examples/scenes/default.json, embedded at build time.
 * Example: Examples/scenes/default.json
 */
#ifndef vtkSDFDefaultScene_h
#define vtkSDFDefaultScene_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"
#include "vtkSDFClassMacros.h" // vtkSDFObjectClassMacro

#include <string> // std::string

class vtkSDFScene;

class SDFTRACECORE_EXPORT vtkSDFDefaultScene : public vtkObject
{
  vtkSDFObjectClassMacro(vtkSDFDefaultScene);

public:
  /** The default scene's JSON text. */
  static std::string GetJSON();

  /** A new scene read from GetJSON() (the caller owns the reference). */
  VTK_NEWINSTANCE static vtkSDFScene* CreateScene();
};

#endif
