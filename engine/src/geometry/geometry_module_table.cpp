// The geometry library's table (geometry_module.h): the one symbol the engine looks up in it.

#include "geometry/geometry_module.h"

extern "C" const iastudio::GeometryModule* iastudio_geometry_module() {
  namespace occt = iastudio::occt;
  // Field by field: a wrong or missing one is a compile error, not a call through the wrong slot.
  static const iastudio::GeometryModule table = [] {
    iastudio::GeometryModule t{};
    t.listExamples = occt::listExamples;
    t.buildExample = occt::buildExample;
    t.intendedSweepDirection = occt::intendedSweepDirection;
    t.importModel = occt::importModel;
    t.loadModel = occt::loadModel;
    t.writeStep = occt::writeStep;
    t.writeBrep = occt::writeBrep;
    t.displayMesh = occt::displayMesh;
    t.prepareDisplay = occt::prepareDisplay;
    t.displayNotes = occt::displayNotes;
    t.surfaceNormalAt = occt::surfaceNormalAt;
    t.contactText = occt::contactText;
    t.imprintAndMerge = occt::imprintAndMerge;
    t.unmergedContacts = occt::unmergedContacts;
    t.sharedEntities = occt::sharedEntities;
    return t;
  }();
  return &table;
}
