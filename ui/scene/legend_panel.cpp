#include "legend_panel.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProp.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace iastudio::ui {

namespace {

constexpr int kMargin = 8;     // panel to the viewport's corner
constexpr int kPadding = 4;    // panel edge to its contents
constexpr int kSwatch = 10;    // side of a colour swatch
constexpr int kSwatchGap = 6;  // swatch to its text
constexpr int kTextDpi = 72;   // vtkRenderWindow's default

/// A rectangle in pixels below and right of the corner (y grows downwards), in one colour.
void addRect(vtkPoints* points, vtkCellArray* cells, vtkUnsignedCharArray* colors, double x0,
             double y0, double x1, double y1, const std::array<unsigned char, 4>& rgba) {
  const vtkIdType ids[4] = {
      points->InsertNextPoint(x0, -y0, 0), points->InsertNextPoint(x1, -y0, 0),
      points->InsertNextPoint(x1, -y1, 0), points->InsertNextPoint(x0, -y1, 0)};
  cells->InsertNextCell(4, ids);
  colors->InsertNextTypedTuple(rgba.data());
}

std::array<unsigned char, 4> bytes(const Rgb& c, double alpha = 1) {
  return {static_cast<unsigned char>(c[0] * 255), static_cast<unsigned char>(c[1] * 255),
          static_cast<unsigned char>(c[2] * 255), static_cast<unsigned char>(alpha * 255)};
}

void styleText(vtkTextProperty* p, int fontSize) {
  p->SetFontSize(fontSize);
  p->SetColor(0.08, 0.09, 0.12);
  p->SetVerticalJustificationToCentered();
  p->SetJustificationToLeft();
}

/// The panel's layout in pixels from the viewport's top-left corner.
struct Layout {
  int fontSize;
  double margin, padding, swatch, lineHeight, textX, right, bottom;
};

Layout layoutOf(const std::vector<std::pair<std::string, Rgb>>& entries, double scale) {
  scale = std::max(scale, 0.25);
  Layout l;
  l.fontSize = static_cast<int>(std::lround(kLegendFontSize * scale));
  l.margin = kMargin * scale, l.padding = kPadding * scale, l.swatch = kSwatch * scale;
  l.lineHeight = kLegendLineHeight * scale;
  int widest = 0;
  vtkNew<vtkTextProperty> measure;
  styleText(measure, l.fontSize);
  vtkTextRenderer* metrics = vtkTextRenderer::GetInstance();
  for (const auto& [text, color] : entries) {
    int box[4] = {0, 0, 0, 0};
    if (metrics && metrics->GetBoundingBox(measure, text, box, kTextDpi))
      widest = std::max(widest, box[1] - box[0]);
    else
      widest = std::max(widest, static_cast<int>(text.size()) * l.fontSize * 6 / 10);
  }
  l.textX = l.margin + l.padding + l.swatch + kSwatchGap * scale;
  // The measure runs without the window and comes out a little short of what is drawn (about
  // 8 % at 12 points): room for that.
  l.right = l.textX + 1.1 * widest + l.padding;
  l.bottom = l.margin + 2 * l.padding + static_cast<double>(entries.size()) * l.lineHeight;
  return l;
}

}  // namespace

LegendExtent legendExtent(const std::vector<std::pair<std::string, Rgb>>& entries, double scale) {
  if (entries.empty()) return {};
  const Layout l = layoutOf(entries, scale);
  return {l.right, l.bottom};
}

std::vector<vtkSmartPointer<vtkProp>> legendPanel(
    const std::vector<std::pair<std::string, Rgb>>& entries, double scale) {
  std::vector<vtkSmartPointer<vtkProp>> props;
  if (entries.empty()) return props;
  const Layout l = layoutOf(entries, scale);
  const int fontSize = l.fontSize;
  const double margin = l.margin, padding = l.padding, swatch = l.swatch;
  const double lineHeight = l.lineHeight, textX = l.textX, right = l.right, bottom = l.bottom;
  // The top-left corner of the viewport; everything else is a pixel offset from it.
  auto corner = vtkSmartPointer<vtkCoordinate>::New();
  corner->SetCoordinateSystemToNormalizedViewport();
  corner->SetValue(0, 1);

  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(4);
  addRect(points, cells, colors, margin, margin, right, bottom, bytes({0.98, 0.98, 0.98}, 0.85));
  for (size_t i = 0; i < entries.size(); ++i) {
    const double middle = margin + padding + (static_cast<double>(i) + 0.5) * lineHeight;
    const double x0 = margin + padding;
    addRect(points, cells, colors, x0, middle - swatch / 2.0, x0 + swatch, middle + swatch / 2.0,
            bytes(entries[i].second));

    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->SetInput(entries[i].first.c_str());
    styleText(text->GetTextProperty(), fontSize);
    text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
    text->GetPositionCoordinate()->SetReferenceCoordinate(corner);
    text->GetPositionCoordinate()->SetValue(textX, -middle);
    text->PickableOff();
    props.push_back(text);
  }
  auto panel = vtkSmartPointer<vtkPolyData>::New();
  panel->SetPoints(points);
  panel->SetPolys(cells);
  panel->GetCellData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(panel);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(0, 1);
  actor->PickableOff();
  // The panel first, so the texts are drawn over it.
  props.insert(props.begin(), actor);
  return props;
}

}  // namespace iastudio::ui
