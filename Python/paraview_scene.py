"""A scene file's world (camera, lights, background, material, props) in a ParaView view.

The "SDF Scene" source gives ParaView the SDF and its time; the rest of a scene file
belongs to the renderer. These functions read it with vtkSDFSceneImporter, the reader
`sdftrace render` uses, and set what ParaView's view and the "SDF Surface"
representation can take:

    from paraview.simple import *
    LoadPlugin("SDFTrace.so", remote=False, ns=globals())
    import sdftrace
    scene = SDFScene(FileName="Examples/scenes/default.json")
    view = GetActiveViewOrCreate("RenderView")
    sdf_display, props, props_display = sdftrace.show_scene(scene, view)
    Render(view)

Run them in pvpython, pvbatch or the GUI's Python shell, with this package on PYTHONPATH
and the plugin loaded. What a view cannot take is listed in the "skipped" entry of
apply_scene_view's result (shadow maps, "distance" colouring); see Plugin/ParaView/README.md.
"""

# ParaView's "SDF Coloring" entries, by vtkSDFMapper's coloring mode.
_COLORING = {0: "Solid", 1: "Nodes", 2: "Steps"}
# ParaView's light "Coords", by vtkLight's light type.
_LIGHT_COORDS = {1: "Headlight", 2: "Camera", 3: "Scene"}


def _scene_text(source):
    """(file name, text) of the scene a SDF Scene or SDF Scene Props proxy reads."""
    from . import vtkSDFDefaultScene
    text = source.GetPropertyValue("SceneText") or ""
    name = source.GetPropertyValue("FileName") or ""
    if text:
        return "", text
    if name:
        return name, ""
    return "", vtkSDFDefaultScene.GetJSON()


def import_scene(source):
    """The vtkSDFSceneImporter of the proxy's scene, read into an offscreen window it
    holds (nothing is rendered). Raises RuntimeError with the importer's error."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    from vtkmodules.vtkCommonCore import vtkCommand
    from . import vtkSDFSceneImporter
    name, text = _scene_text(source)
    importer = vtkSDFSceneImporter()
    if name:
        importer.SetFileName(name)
    else:
        importer.SetInputString(text)
    # The error is raised below, once; keep it off ParaView's output window.
    importer.AddObserver(vtkCommand.ErrorEvent, lambda *args: None)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    importer.SetRenderWindow(window)
    importer.Read()
    if importer.GetLastError():
        raise RuntimeError(importer.GetLastError())
    return importer


def _copy(target, source, names, prefix=""):
    """target.<prefix><Name> = source.Get<Name>() for each name (tuples as lists)."""
    for name in names:
        value = getattr(source, "Get" + name)()
        setattr(target, prefix + name, list(value) if isinstance(value, tuple) else value)


def _apply_camera(view, camera):
    _copy(view, camera, ("Position", "FocalPoint", "ViewUp", "ViewAngle",
                         "ParallelProjection", "ParallelScale"), prefix="Camera")


def _apply_lights(view, renderer):
    """The scene's lights replace the view's added lights; its light kit is the view's."""
    from paraview.simple import AddLight, RemoveLight
    from . import vtkSDFSceneImporter
    for light in list(view.AdditionalLights):
        RemoveLight(light)
    kit = False
    lights = renderer.GetLights()
    for i in range(lights.GetNumberOfItems()):
        light = lights.GetItemAsObject(i)
        info = light.GetInformation()
        if info and info.Has(vtkSDFSceneImporter.LIGHT_KIT()):
            kit = True
            continue
        added = AddLight(view=view)
        added.Coords = _LIGHT_COORDS[light.GetLightType()]
        added.Type = "Positional" if light.GetPositional() else "Directional"
        _copy(added, light, ("Position", "FocalPoint", "ConeAngle", "DiffuseColor", "Intensity"))
    view.UseLight = 1 if kit else 0


def _apply_display(display, importer, skipped):
    """The material, colouring and tracing settings on an SDF Surface display."""
    prop = importer.GetSDFActor().GetProperty()
    _copy(display, prop, ("AmbientColor", "DiffuseColor", "SpecularColor", "Ambient", "Diffuse",
                          "Specular", "SpecularPower", "Opacity"))
    mapper = importer.GetSDFMapper()
    mode = mapper.GetColoringMode()
    if mode in _COLORING:
        display.SDFColoring = _COLORING[mode]
    else:
        skipped.append("distance coloring (the colorSDF node)")
    display.SDFColorRange = list(mapper.GetColorRange())
    display.SDFMaximumSteps = mapper.GetMaximumSteps()
    display.SDFShadows = int(mapper.GetShadows())
    display.SDFAmbientOcclusion = int(mapper.GetAmbientOcclusion())


def apply_scene_view(view, source, display=None):
    """Applies the scene of `source` (an SDF Scene or SDF Scene Props proxy) to `view`:
    its camera (or the camera `sdftrace render` resets to the scene's bounds), its lights
    in place of the view's added lights, its light kit as the view's, its background;
    with `display` (the SDF Surface display of the source) also its material, colouring,
    soft shadows, ambient occlusion and step cap.

    Updates the animation from the data's time steps (ParaView's
    UpdateAnimationUsingDataTimeSteps), which moves an animation time outside the
    sources' range to its start: for a fresh session, the scene's time. Renders the view
    once first: paraview.simple resets the camera on the first render of a session,
    which would undo the scene's camera.

    Returns {"size": [w, h], "time": t, "props": n, "skipped": [...]}: the scene's render
    size (set the view's ViewSize or the screenshot's ImageResolution to it for the
    command line's framing), its time, its number of props, and what the view cannot
    take. Raises RuntimeError for a scene the importer refuses."""
    from paraview import simple
    from . import vtkSDFSceneImporter
    importer = import_scene(source)
    renderer = importer.GetRenderer()
    skipped = []
    simple.GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    simple.Render(view)
    _apply_camera(view, renderer.GetActiveCamera())
    _apply_lights(view, renderer)
    view.UseColorPaletteForBackground = 0
    view.Background = list(renderer.GetBackground())
    if vtkSDFSceneImporter.UsesShadowMaps(renderer):
        skipped.append("shadow maps")
    if display is not None:
        _apply_display(display, importer, skipped)
    return {"size": list(importer.GetRenderWindow().GetSize()),
            "time": importer.GetScene().GetTime(),
            "props": importer.GetNumberOfPropActors(), "skipped": skipped}


def show_scene(source, view=None, props=True):
    """Shows an SDF Scene as `sdftrace render` draws it: the source as SDF Surface with
    the scene's world (apply_scene_view) and, when the scene has props and `props` is
    true, a companion SDF Scene Props source (same file or text) shown with the props'
    own colours (PropRGBA, unmapped).
    Returns (SDF display, props source or None, props display or None)."""
    from paraview import simple
    view = view or simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(source, view)
    display.SetRepresentationType("SDF Surface")
    info = apply_scene_view(view, source, display)
    props_source = props_display = None
    if props and info["props"] > 0:
        props_source = simple.SDFSceneProps(FileName=source.FileName,
                                            SceneText=source.SceneText)
        props_display = simple.Show(props_source, view)
        simple.ColorBy(props_display, ("POINTS", "PropRGBA"))
        props_display.MapScalars = 0
    return display, props_source, props_display
