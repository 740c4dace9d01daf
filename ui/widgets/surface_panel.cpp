#include "surface_panel.h"

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace iastudio::ui {

namespace {

constexpr Scheme kSchemes[] = {Scheme::Map, Scheme::Submap, Scheme::Pave, Scheme::TriPrimitive};
constexpr VertexType kTypes[] = {VertexType::End, VertexType::Corner, VertexType::Side,
                                 VertexType::Reversal};

QTableWidget* table(const QStringList& headers, QWidget* parent) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(false);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  return t;
}

QTableWidgetItem* cell(const QString& text) { return new QTableWidgetItem(text); }

}  // namespace

SurfacePanel::SurfacePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  title_ = new QLabel(this);
  layout->addWidget(title_);
  scheme_ = new QComboBox(this);
  scheme_->setObjectName("schemeBox");
  scheme_->addItem(tr("automatic"));
  for (Scheme s : kSchemes) scheme_->addItem(QString::fromStdString(schemeName(s)));
  scheme_->setToolTip(
      tr("How the surface is meshed: map and submap tie opposite sides' "
         "intervals, pave needs an even boundary sum; automatic picks from the "
         "vertex types"));
  layout->addWidget(scheme_);
  loopMin_ = new QSpinBox(this);
  loopMin_->setObjectName("loopMinimumBox");
  loopMin_->setRange(0, 1000000);
  loopMin_->setPrefix(tr("every loop at least "));
  loopMin_->setSpecialValueText(tr("no loop minimum"));
  loopMin_->setToolTip(tr("Every loop of this surface gets at least this many intervals"));
  layout->addWidget(loopMin_);
  reason_ = new QLabel(this);
  reason_->setWordWrap(true);
  layout->addWidget(reason_);
  role_ = new QLabel(this);
  role_->setWordWrap(true);
  layout->addWidget(role_);
  layout->addWidget(new QLabel(tr("Vertex types"), this));
  vertices_ = table({tr("vertex"), tr("loop"), tr("angle"), tr("type")}, this);
  layout->addWidget(vertices_, 1);
  layout->addWidget(new QLabel(tr("Constraints"), this));
  rows_ = table({tr("#"), tr("kind"), tr("row")}, this);
  layout->addWidget(rows_, 1);

  // One edit per finished entry, not per keystroke or arrow click.
  connect(loopMin_, &QSpinBox::editingFinished, this, [this] {
    if (filling_ || loopMin_->value() == shownLoopMin_) return;
    shownLoopMin_ = loopMin_->value();
    emit loopMinimumChosen(surface_,
                           shownLoopMin_ == 0 ? std::nullopt : std::optional<long>(shownLoopMin_));
  });
  connect(scheme_, &QComboBox::activated, this, [this](int index) {
    if (filling_) return;
    emit schemeChosen(surface_,
                      index == 0 ? std::nullopt : std::optional<Scheme>(kSchemes[index - 1]));
  });
}

void SurfacePanel::show(const Model& model, const ConstraintSystem& system,
                        const Settings& settings, Id surface) {
  filling_ = true;
  surface_ = surface;
  const SurfaceAnalysis& a = system.surfaces[surface];
  const SurfaceSettings* user = nullptr;
  if (auto it = settings.surfaces.find(surface); it != settings.surfaces.end()) user = &it->second;
  title_->setText(QString("<b>%1</b>: %2")
                      .arg(QString::fromStdString(displayName(EntityKind::Surface, surface)),
                           QString::fromStdString(schemeName(a.scheme))));
  int index = 0;
  if (user && user->scheme)
    for (int i = 0; i < 4; ++i)
      if (kSchemes[i] == *user->scheme) index = i + 1;
  scheme_->setItemText(0, tr("automatic (%1)")
                              .arg(QString::fromStdString(a.userScheme ? std::string("user")
                                                                       : schemeName(a.scheme))));
  scheme_->setCurrentIndex(index);
  shownLoopMin_ = user && user->loopMin ? static_cast<int>(*user->loopMin) : 0;
  loopMin_->setValue(shownLoopMin_);
  reason_->setText(QString::fromStdString(a.reason));
  // Its part in a sweep, as the engine found it.
  QString role = tr("not in a sweep");
  for (const VolumeSweep& sweep : system.sweeps) {
    const QString volume =
        QString::fromStdString(displayName(EntityKind::Volume, sweep.spec.volume));
    for (const SuperVertex& g : sweep.superVertices)
      if (std::count(g.surfaces.begin(), g.surfaces.end(), surface))
        role = tr("%1 of %2 (group %3, %4 loops)")
                   .arg(g.source ? tr("source") : tr("target"), volume)
                   .arg(g.id)
                   .arg(g.subVertices.size());
    for (const LinkingSet& l : sweep.linkingSets)
      if (std::count(l.surfaces.begin(), l.surfaces.end(), surface))
        role = tr("linking surface of %1: linking set %2 (%3)")
                   .arg(volume)
                   .arg(l.id)
                   .arg(QString::fromStdString(linkingSetKindName(l.kind)));
  }
  role_->setText(role);

  vertices_->setRowCount(0);
  for (const LoopLabels& l : a.loops) {
    const Loop& loop = model.loop(l.loop);
    for (size_t k = 0; k < loop.uses.size(); ++k) {
      const int row = vertices_->rowCount();
      vertices_->insertRow(row);
      const Id vertex = loop.vertices[k];
      vertices_->setItem(row, 0, cell(QString::number(vertex)));
      vertices_->setItem(row, 1,
                         cell(QString("%1 %2").arg(l.outer ? "outer" : "inner").arg(l.loop)));
      vertices_->setItem(row, 2,
                         cell(QString::number(std::lround(loop.interiorAngles[k] * 180 / M_PI))));
      auto* type = new QComboBox(vertices_);
      type->setToolTip(
          tr("The vertex type the scheme uses here (End, Side, Corner, Reversal); "
             "auto: from the interior angle"));
      type->addItem(tr("auto"));
      for (VertexType t : kTypes) type->addItem(QString::fromStdString(vertexTypeName(t)));
      const bool overridden = user && user->vertexTypes.count(vertex);
      int current = 0;
      for (int i = 0; i < 4; ++i)
        if (kTypes[i] == l.vertexTypes[k]) current = i + 1;
      type->setItemText(0, tr("auto (%1)")
                               .arg(QString::fromStdString(
                                   vertexTypeName(classifyInteriorAngle(loop.interiorAngles[k])))));
      type->setCurrentIndex(overridden ? current : 0);
      connect(type, &QComboBox::activated, this, [this, vertex](int i) {
        emit vertexTypeChosen(surface_, vertex,
                              i == 0 ? std::nullopt : std::optional<VertexType>(kTypes[i - 1]));
      });
      vertices_->setCellWidget(row, 3, type);
    }
  }
  vertices_->resizeColumnsToContents();

  rows_->setRowCount(0);
  for (const ConstraintRow& r : system.rows) {
    if (r.origin.entityKind != EntityKind::Surface || r.origin.entity != surface) continue;
    const int row = rows_->rowCount();
    rows_->insertRow(row);
    rows_->setItem(row, 0, cell(QString::number(r.id)));
    rows_->setItem(row, 1, cell(QString::fromStdString(rowKindName(r.origin.kind))));
    const std::string& text = r.text;
    rows_->setItem(row, 2, cell(QString::fromStdString(text.substr(text.find(": ") + 2))));
  }
  rows_->resizeColumnsToContents();
  filling_ = false;
}

}  // namespace iastudio::ui
