// GLSL emission tests: entry points and uniform layout, parameter values change only the
// uniforms while tree structure changes the source (and GetStructureKey), and the
// emitted source compiles with glslangValidator when it is installed.
#include "SDFTestUtilities.h"

#include "vtkSDFGLSLWriter.h"
#include "vtkSDFSphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <unistd.h>

using namespace sdftest;

namespace
{
std::string Emit(vtkSDFNode* root, std::vector<float>* values = nullptr)
{
  vtkNew<vtkSDFGLSLWriter> w;
  EXPECT_TRUE(w->AddScene(root, "sdfMap"));
  if (values)
  {
    w->CollectUniformValues(*values);
  }
  return w->GetSource();
}

// The largest literal index of sdfP[] used in the source (after its declaration), or -1.
int MaxUniformIndex(const std::string& source)
{
  static const std::regex index("sdfP\\[([0-9]+)\\]");
  const std::string body = source.substr(source.find("];") + 2);
  int m = -1;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), index);
       it != std::sregex_iterator(); ++it)
  {
    m = std::max(m, std::stoi((*it)[1].str()));
  }
  return m;
}

std::string FindValidator()
{
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
  {
    const std::string candidate = dir + "/glslangValidator";
    if (!dir.empty() && access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
  }
  return std::string();
}

// Compiles a fragment shader around the source; returns the validator's exit status and
// fills log with its output.
int Validate(const std::string& validator, const std::string& source, const std::string& name,
  std::string& log)
{
  const std::string frag = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/" + name + ".frag";
  const std::string out = frag + ".log";
  {
    std::ofstream f(frag);
    f << "#version 150\nout vec4 fragColor;\n"
      << source
      << "\nvoid main(){ fragColor = vec4(sdfMap(vec3(0.0)), sdfMapc(vec3(1.0)).yzw); }\n";
  }
  const std::string cmd = "\"" + validator + "\" \"" + frag + "\" > \"" + out + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream l(out);
  std::stringstream ss;
  ss << l.rdbuf();
  log = ss.str();
  return status;
}
}

//------------------------------------------------------------------------------
TEST(SDFGLSL, SourceHasEntriesLibraryAndUniforms)
{
  NodePtr root = EveryNodeTree();
  vtkNew<vtkSDFGLSLWriter> w;
  ASSERT_TRUE(w->AddScene(root, "sdfMap"));
  const std::string src = w->GetSource();
  const int n = w->GetNumberOfUniformValues();
  EXPECT_NE(src.find("uniform float sdfP[" + std::to_string(n) + "];"), std::string::npos);
  EXPECT_NE(src.find("float sdfMap(vec3 p)"), std::string::npos);
  EXPECT_NE(src.find("vec4 sdfMapc(vec3 p)"), std::string::npos);
  for (const char* f : { "float sdfSphere(", "float sdfCappedCone(", "float sdfSmoothUnion(",
         "float sdfClampToRegion(", "vec3 sdfTwistY(", "vec3 sdfBendZ(", "float sdfBlobTerm(" })
  {
    EXPECT_NE(src.find(f), std::string::npos) << f;
  }
  EXPECT_NE(vtkSDFGLSLWriter::GetLibrarySource().find("float sdfBox("), std::string::npos);
  // Uniform layout: the pre-order concatenation of the packed values, every index the
  // source uses inside the array.
  std::vector<float> values;
  w->CollectUniformValues(values);
  std::vector<float> expected;
  root->AppendPackedValues(expected);
  EXPECT_EQ(values, expected);
  EXPECT_EQ(static_cast<int>(values.size()), n);
  EXPECT_EQ(MaxUniformIndex(src), n - 1);
  // Two functions per node, each defined once.
  std::set<std::string> names;
  static const std::regex def("\\n(float|vec4) (sdfN[0-9]+c?)\\(vec3 p\\)");
  int defs = 0;
  for (auto it = std::sregex_iterator(src.begin(), src.end(), def); it != std::sregex_iterator();
       ++it, ++defs)
  {
    EXPECT_TRUE(names.insert((*it)[2].str()).second) << (*it)[2].str() << " defined twice";
  }
  EXPECT_GE(defs, 2 * 26);
  EXPECT_EQ(defs % 2, 0);
}

TEST(SDFGLSL, UniformOffsetsMatchTheValues)
{
  // union(sphere, box): the union packs its colour (3), then the sphere's centre and
  // radius follow, then the box.
  auto sphere = Sphere(dvec3(1, 2, 3), 0.75);
  auto box = Box(dvec3(-1, 0, 0), dvec3(0.5, 0.25, 2.0));
  auto u = With<vtkSDFBoolean>({ sphere, box });
  std::vector<float> values;
  const std::string src = Emit(u, &values);
  EXPECT_NE(src.find("sdfSphere(p - vec3(sdfP[3], sdfP[4], sdfP[5]), sdfP[6])"), std::string::npos)
    << src;
  EXPECT_FLOAT_EQ(values[3], 1.0f);
  EXPECT_FLOAT_EQ(values[5], 3.0f);
  EXPECT_FLOAT_EQ(values[6], 0.75f);
  const size_t boxAt = 3 + sphere->GetPackedValues().size();
  EXPECT_NE(src.find("sdfBox(p - vec3(sdfP[" + std::to_string(boxAt) + "]"), std::string::npos)
    << src;
  EXPECT_FLOAT_EQ(values[boxAt + 5], 2.0f);
}

//------------------------------------------------------------------------------
// A new value is a new upload, never a new shader.
TEST(SDFGLSL, ParameterValuesChangeUniformsOnly)
{
  auto sphere = Sphere(dvec3(0.0), 1.0);
  auto twist =
    Param(With<vtkSDFTwist>({ RoundedBox(dvec3(0.0), dvec3(1, 3, 1), 0.2) }), "rate", 0.1);
  auto blobs = Blobs({ { 0, 0, 0 }, { 1, 0, 0 } }, -0.5);
  auto root = With<vtkSDFBoolean>({ sphere, twist, blobs });
  vtkNew<vtkSDFGLSLWriter> w;
  ASSERT_TRUE(w->AddScene(root, "sdfMap"));
  const std::string src0 = w->GetSource();
  const std::string key0 = root->GetStructureKey();
  std::vector<float> v0;
  w->CollectUniformValues(v0);

  sphere->SetRadius(2.5);
  twist->SetRate(0.4);
  blobs->SetCenter(1, 0.2, 0.3, 0.4);
  blobs->SetThreshold(-0.8);
  sphere->SetColor(1, 0, 0); // a leaf's colour is a uniform too
  std::vector<float> v1;
  w->CollectUniformValues(v1);
  ASSERT_EQ(v1.size(), v0.size());
  EXPECT_NE(v1, v0);
  std::vector<float> now;
  root->AppendPackedValues(now);
  EXPECT_EQ(v1, now);
  EXPECT_NE(std::find(v1.begin(), v1.end(), 2.5f), v1.end());
  EXPECT_EQ(std::find(v0.begin(), v0.end(), 2.5f), v0.end());
  EXPECT_EQ(Emit(root), src0) << "a parameter value changed the source";
  EXPECT_EQ(root->GetStructureKey(), key0);

  // Time: the expression's value moves, the source does not.
  ASSERT_TRUE(twist->SetParameterExpression("rate", 0, "sin(4*t)/10"));
  root->SetTime(0.2);
  std::vector<float> v2;
  w->CollectUniformValues(v2);
  root->SetTime(0.3);
  std::vector<float> v3;
  w->CollectUniformValues(v3);
  EXPECT_NE(v2, v3);
  EXPECT_EQ(Emit(root), src0);
  EXPECT_EQ(root->GetStructureKey(), key0);
}

//------------------------------------------------------------------------------
// InlineConstants: the values that do not depend on time are literals (exactly the
// packed floats), the others stay uniforms, so time still changes no shader while an
// edit does; the source compiles.
TEST(SDFGLSL, InlinedConstantsAreLiteralsAndTimeStaysUniform)
{
  auto root = SeedScene();
  root->SetTime(0.5);
  auto inlined = [&]()
  {
    vtkNew<vtkSDFGLSLWriter> w;
    w->InlineConstantsOn();
    EXPECT_TRUE(w->AddScene(root, "sdfMap"));
    return w->GetSource();
  };
  const std::string src = inlined();
  std::vector<char> timeDependent;
  root->AppendPackedTimeDependence(timeDependent);
  std::vector<float> values;
  root->AppendPackedValues(values);
  ASSERT_EQ(timeDependent.size(), values.size());

  // Every sdfP[i] left in the body is a time-dependent value, and every time-dependent
  // value that the distance uses is one: the twist's rate and the blend's factor.
  static const std::regex index("sdfP\\[([0-9]+)\\]");
  const std::string library = vtkSDFGLSLWriter::GetLibrarySource();
  ASSERT_NE(src.find(library), std::string::npos);
  const std::string body = src.substr(src.find(library) + library.size());
  std::set<int> used;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), index);
       it != std::sregex_iterator(); ++it)
  {
    used.insert(std::stoi((*it)[1].str()));
  }
  ASSERT_FALSE(used.empty());
  for (int i : used)
  {
    EXPECT_TRUE(timeDependent[static_cast<size_t>(i)]) << "sdfP[" << i << "] is constant";
  }
  const int dependent = static_cast<int>(std::count(timeDependent.begin(), timeDependent.end(), 1));
  EXPECT_GE(dependent, 2);
  // The union's culling boxes of the twist and the blend depend on time too.
  EXPECT_LT(dependent, static_cast<int>(values.size()) / 2);

  // The sphere's radius 3 and the torus's radii as literals that read back exactly.
  EXPECT_NE(src.find("(3.0)"), std::string::npos) << src;
  EXPECT_NE(src.find("(5.0)"), std::string::npos) << src;
  static const std::regex literal("\\((-?[0-9][0-9.e+-]*)\\)");
  std::set<float> packed(values.begin(), values.end());
  int literals = 0;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), literal);
       it != std::sregex_iterator(); ++it, ++literals)
  {
    const float v = std::strtof((*it)[1].str().c_str(), nullptr);
    EXPECT_TRUE(packed.count(v)) << (*it)[1].str() << " is no packed value";
  }
  EXPECT_GT(literals, 10);

  // Time moves uniforms only; an edit of a constant changes the source.
  root->SetTime(1.7);
  EXPECT_EQ(inlined(), src);
  auto sphere = vtkSDFSphere::SafeDownCast(root->GetChild(0)->GetChild(0));
  ASSERT_NE(sphere, nullptr);
  sphere->SetRadius(2.5);
  const std::string edited = inlined();
  EXPECT_NE(edited, src);
  EXPECT_NE(edited.find("(2.5)"), std::string::npos);
  // Off (the default), the same tree is all uniforms.
  EXPECT_EQ(Emit(root).find("(2.5)"), std::string::npos);

  const std::string validator = FindValidator();
  if (!validator.empty())
  {
    std::string log;
    EXPECT_EQ(Validate(validator, edited, "inlined", log), 0) << log;
    EXPECT_EQ(Validate(
                validator,
                [&]()
                {
                  vtkNew<vtkSDFGLSLWriter> w;
                  w->InlineConstantsOn();
                  EXPECT_TRUE(w->AddScene(EveryNodeTree(), "sdfMap"));
                  return w->GetSource();
                }(),
                "inlined_every_node", log),
      0)
      << log;
  }
}

//------------------------------------------------------------------------------
// A change of tree structure changes the source, and the structure key with it.
TEST(SDFGLSL, StructureChangesChangeSourceAndKey)
{
  auto build = []
  {
    auto blobs = Blobs({ { 0, 0, 0 }, { 1, 0, 0 } }, -0.5);
    return With<vtkSDFBoolean>({ Sphere(dvec3(0.0), 1.0), blobs });
  };
  auto root = build();
  const std::string src0 = Emit(root);
  const std::string key0 = root->GetStructureKey();
  // The same structure built again, with other values, gives the same source and key.
  auto other = build();
  static_cast<vtkSDFSphere*>(other->GetChild(0))->SetRadius(3.0);
  static_cast<vtkSDFBlobs*>(other->GetChild(1))->SetCenter(0, 5, 5, 5);
  EXPECT_EQ(Emit(other), src0);
  EXPECT_EQ(other->GetStructureKey(), key0);

  std::set<std::string> sources = { src0 };
  std::set<std::string> keys = { key0 };
  auto changed = [&](const char* what)
  {
    const std::string src = Emit(root);
    const std::string key = root->GetStructureKey();
    EXPECT_TRUE(sources.insert(src).second) << what << ": the source did not change";
    EXPECT_TRUE(keys.insert(key).second) << what << ": the key did not change";
  };
  // One more child.
  root->AddChild(Box(dvec3(0.0), dvec3(1.0)));
  changed("a new child");
  // One more blob centre.
  static_cast<vtkSDFBlobs*>(root->GetChild(1))->AddCenter(0, 1, 0);
  changed("a new blob centre");
  // A child replaced by one of another type.
  root->SetChild(0, Torus(dvec3(0.0), 1.0, 0.2));
  changed("a replaced child");
  // A nested operator.
  root->SetChild(2, With<vtkSDFTranslate>({ Box(dvec3(0.0), dvec3(1.0)) }));
  changed("a nested transform");
  // An operator's own colour makes it emit its colour function differently; unsetting
  // it goes back to the previous source and key.
  const std::string srcBefore = Emit(root);
  const std::string keyBefore = root->GetStructureKey();
  root->SetColor(0, 1, 0);
  changed("an operator's colour");
  root->UnsetColor();
  EXPECT_EQ(Emit(root), srcBefore);
  EXPECT_EQ(root->GetStructureKey(), keyBefore);
  // A leaf's colour is only a uniform: neither the source nor the key change.
  root->GetChild(0)->SetColor(1, 0, 0);
  EXPECT_EQ(Emit(root), srcBefore);
  EXPECT_EQ(root->GetStructureKey(), keyBefore);
}

//------------------------------------------------------------------------------
TEST(SDFGLSL, IncompleteTreesAreRefused)
{
  vtkNew<vtkSDFGLSLWriter> w;
  ErrorCatcher errors(w);
  EXPECT_FALSE(w->AddScene(nullptr, "sdfMap"));
  EXPECT_FALSE(w->AddScene(Sphere(dvec3(0.0), 1), nullptr));
  auto bad = With<vtkSDFBoolean>(
    { Sphere(dvec3(0.0), 1), MakeOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE) });
  EXPECT_FALSE(w->AddScene(bad, "sdfMap"));
  EXPECT_TRUE(errors.Contains("difference")) << errors.All();
  EXPECT_EQ(w->GetSource().find("sdfMap"), std::string::npos);
  EXPECT_EQ(w->GetNumberOfUniformValues(), 1);
}

TEST(SDFGLSL, SeveralScenesAndReset)
{
  auto a = Sphere(dvec3(0.0), 1.0);
  auto b = Param(With<vtkSDFTwist>({ Box(dvec3(0.0), dvec3(0.5, 2, 0.5)) }), "rate", 0.3);
  vtkNew<vtkSDFGLSLWriter> w;
  ASSERT_TRUE(w->AddScene(a, "sdfA"));
  ASSERT_TRUE(w->AddScene(b, "sdfB"));
  const std::string src = w->GetSource();
  EXPECT_NE(src.find("float sdfA(vec3 p)"), std::string::npos);
  EXPECT_NE(src.find("vec4 sdfBc(vec3 p)"), std::string::npos);
  std::vector<float> values;
  w->CollectUniformValues(values);
  std::vector<float> expected;
  a->AppendPackedValues(expected);
  b->AppendPackedValues(expected);
  EXPECT_EQ(values, expected);
  EXPECT_EQ(MaxUniformIndex(src), static_cast<int>(expected.size()) - 1);
  // The second scene's functions read past the first one's values.
  EXPECT_NE(
    src.find("sdfP[" + std::to_string(a->GetPackedValues().size()) + "]"), std::string::npos);
  w->Reset();
  EXPECT_EQ(w->GetSource().find("float sdfA(vec3"), std::string::npos);
  EXPECT_EQ(w->GetNumberOfUniformValues(), 1);
  w->CollectUniformValues(values);
  EXPECT_EQ(values.size(), 1u);
}

//------------------------------------------------------------------------------
// The emitted GLSL compiles. The negative control proves a broken shader is caught.
TEST(SDFGLSL, EmittedSourceCompiles)
{
  const std::string validator = FindValidator();
  if (validator.empty())
  {
    GTEST_SKIP() << "glslangValidator not found (Debian package glslang-tools); the GLSL "
                    "compile check is skipped";
  }
  std::string log;
  // A tree with every node type, with and without operator colours.
  NodePtr every = EveryNodeTree();
  EXPECT_EQ(Validate(validator, Emit(every), "every_node", log), 0) << log;
  EXPECT_EQ(log.find("ERROR"), std::string::npos) << log;
  every->SetColor(0.2, 0.3, 0.4);
  every->GetChild(0)->SetColor(0.9, 0.1, 0.1);
  every->GetChild(2)->GetChild(0)->SetColor(0.1, 0.9, 0.1);
  EXPECT_EQ(Validate(validator, Emit(every), "every_node_coloured", log), 0) << log;
  // SeedScene() (each validator run costs ~0.2 s: the tree above covers every type).
  EXPECT_EQ(Validate(validator, Emit(SeedScene()), "seed", log), 0) << log;
  // A union with a data-driven run (spheres) beside other children, coloured.
  auto run = Make<vtkSDFBoolean>();
  for (int i = 0; i < 40; ++i)
  {
    run->AddChild(Sphere(dvec3(0.1 * i, 0, 0), 0.2));
  }
  run->AddChild(every);
  ASSERT_EQ(run->GetNumberOfDataDrivenChildren(), 40);
  EXPECT_EQ(Validate(validator, Emit(run), "data_driven_union", log), 0) << log;
  // Negative control: a type error in otherwise valid source.
  const std::string broken = Emit(Sphere(dvec3(0.0), 1)) + "float broken(vec3 p) { return p; }\n";
  EXPECT_NE(Validate(validator, broken, "broken", log), 0);
  EXPECT_NE(log.find("ERROR"), std::string::npos) << log;
}
