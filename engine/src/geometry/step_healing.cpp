#include "geometry/step_healing.h"

#include <Interface_Static.hxx>
#include <Message_ProgressRange.hxx>
#include <Resource_Manager.hxx>
#include <ShapeAlgo.hxx>
#include <ShapeAlgo_AlgoContainer.hxx>
#include <ShapeAlgo_ToolContainer.hxx>
#include <ShapeFix_Face.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeFix_Wire.hxx>
#include <ShapeProcess_ShapeContext.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Shape.hxx>
#include <XSAlgo.hxx>
#include <XSAlgo_AlgoContainer.hxx>

#include <map>
#include <mutex>
#include <string>

namespace iastudio {

namespace {

bool hasFaceWithManyLoops(const TopoDS_Shape& shape) {
  for (TopExp_Explorer face(shape, TopAbs_FACE); face.More(); face.Next()) {
    std::size_t loops = 0;
    for (TopoDS_Iterator it(face.Current()); it.More(); it.Next())
      if (it.Value().ShapeType() == TopAbs_WIRE && ++loops > kManyLoops) return true;
  }
  return false;
}

/// A static name (read.step.resource.name) resolved to its value, or the text itself.
const char* staticValue(const char* name) {
  const char* value = Interface_Static::CVal(name);
  return value && value[0] ? value : name;
}

// Whether the shape being healed has a face of many loops (the reader heals on one thread).
thread_local bool manyLoops = false;

/// Sets manyLoops for one healing, and clears it however the healing ends.
struct LoopsFlag {
  explicit LoopsFlag(bool on) { manyLoops = on; }
  ~LoopsFlag() { manyLoops = false; }
  LoopsFlag(const LoopsFlag&) = delete;
  LoopsFlag& operator=(const LoopsFlag&) = delete;
};

/// The ShapeFix_Shape the reader's default healing uses when its resource file is not found
/// (Debian's OpenCASCADE sets no CSF_STEPDefaults): the two wire checks off for such a shape.
class LoopAwareTools : public ShapeAlgo_ToolContainer {
 public:
  Handle(ShapeFix_Shape) FixShape() const override {
    Handle(ShapeFix_Shape) fix = ShapeAlgo_ToolContainer::FixShape();
    if (manyLoops) {
      fix->FixFaceTool()->FixIntersectingWiresMode() = 0;
      fix->FixWireTool()->FixSelfIntersectionMode() = 0;
    }
    return fix;
  }
};

class LoopAwareHealing : public XSAlgo_AlgoContainer {
 public:
  TopoDS_Shape ProcessShape(const TopoDS_Shape& shape, const Standard_Real precision,
                            const Standard_Real maxTolerance, const Standard_CString resourceFile,
                            const Standard_CString sequence,
                            opencascade::handle<Standard_Transient>& info,
                            const Message_ProgressRange& progress,
                            const Standard_Boolean nonManifold) const override {
    const LoopsFlag flag(!shape.IsNull() && hasFaceWithManyLoops(shape));
    if (!shape.IsNull() && Handle(ShapeProcess_ShapeContext)::DownCast(info).IsNull()) {
      // The context the base would make (it keeps one it is given). When the resource file is
      // found its sequence heals instead, read from the process's cached copy of the file: each
      // shape sets the two modes it needs there.
      Handle(ShapeProcess_ShapeContext) context =
          new ShapeProcess_ShapeContext(shape, staticValue(resourceFile));
      context->SetDetalisation(TopAbs_EDGE);
      setWireChecks(context->ResourceManager(), staticValue(sequence), !manyLoops);
      info = context;
    }
    return XSAlgo_AlgoContainer::ProcessShape(shape, precision, maxTolerance, resourceFile,
                                              sequence, info, progress, nonManifold);
  }

 private:
  void setWireChecks(const opencascade::handle<Resource_Manager>& resources,
                     const std::string& sequence, bool on) const {
    if (resources.IsNull()) return;
    for (const char* mode :
         {".FixShape.FixSelfIntersectionMode", ".FixShape.FixIntersectingWiresMode"}) {
      const std::string key = sequence + mode;
      // The file's own value, remembered before the first change (-1, "decide", if absent).
      auto [it, fresh] = original_.emplace(key, "-1");
      if (fresh && resources->Find(key.c_str())) it->second = resources->Value(key.c_str());
      resources->SetResource(key.c_str(), on ? it->second.c_str() : "0");
    }
  }

  mutable std::map<std::string, std::string> original_;
};

}  // namespace

void installLoopAwareHealing() {
  static std::once_flag once;
  std::call_once(once, [] {
    XSAlgo::Init();  // makes the default containers, which would replace ones set before it
    XSAlgo::SetAlgoContainer(new LoopAwareHealing);
    ShapeAlgo::AlgoContainer()->SetToolContainer(new LoopAwareTools);
  });
}

}  // namespace iastudio
