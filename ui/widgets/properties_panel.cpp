#include "properties_panel.h"

#include <cmath>
#include <set>

namespace iastudio::ui {

namespace {

QString num(double v) { return QString::number(v, 'g', 6); }
QString point(Vec3 p) { return QString("(%1, %2, %3)").arg(num(p.x), num(p.y), num(p.z)); }

QString row(const QString& key, const QString& value) {
  return QString("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(key, value);
}

QString idList(EntityKind kind, const std::vector<Id>& ids) {
  QStringList parts;
  for (Id id : ids) parts << QString::fromStdString(displayName(kind, id));
  return parts.isEmpty() ? QStringLiteral("none") : parts.join(", ");
}

}  // namespace

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTextBrowser(parent) {
  setPlaceholderText(tr("Click a surface or curve in the view or the tree."));
}

void PropertiesPanel::show(const Model* model, const ConstraintSystem* system,
                           std::optional<PickedEntity> entity) {
  if (!model || !entity) {
    clear();
    return;
  }
  setHtml(describeEntity(*model, system, *entity));
}

QString describeEntity(const Model& model, const ConstraintSystem* system, PickedEntity entity) {
  QString html = QString("<h3>%1</h3><table cellspacing=4>")
                     .arg(QString::fromStdString(displayName(entity.kind, entity.id)));
  switch (entity.kind) {
    case EntityKind::Surface: {
      const Surface& s = model.surface(entity.id);
      html += row("geometry", QString::fromStdString(s.geometry));
      if (s.volumes.size() > 1)
        html += row("volumes", idList(EntityKind::Volume, s.volumes) + " (merged)");
      else
        html += row("volume", QString::number(s.volume));
      html += row("area", num(s.area));
      html += row("centroid", point(s.centroid));
      if (s.planar) html += row("outward normal", point(s.planeNormal));
      std::set<Id> adjacent;
      for (Id loopId : s.loops) {
        const Loop& loop = model.loop(loopId);
        QStringList uses, angles;
        for (size_t i = 0; i < loop.uses.size(); ++i) {
          uses << QString("%1curve %2")
                      .arg(loop.uses[i].sense > 0 ? "+" : "-")
                      .arg(loop.uses[i].curve);
          angles << QString::number(std::lround(loop.interiorAngles[i] * 180 / M_PI));
          for (Id other : model.curve(loop.uses[i].curve).surfaces)
            if (other != s.id) adjacent.insert(other);
        }
        html += row(loop.outer ? "outer loop" : "inner loop", uses.join(" "));
        html += row("angles (deg)", angles.join(" "));
      }
      html += row("adjacent", idList(EntityKind::Surface, {adjacent.begin(), adjacent.end()}));
      break;
    }
    case EntityKind::Curve: {
      const Curve& c = model.curve(entity.id);
      html += row("geometry", QString::fromStdString(c.geometry));
      html += row("length", num(c.length));
      html += row("start", QString("vertex %1 %2").arg(c.start).arg(point(c.startPoint)));
      html += row("end", QString("vertex %1 %2").arg(c.end).arg(point(c.endPoint)));
      html += row("midpoint", point(c.midpoint));
      html += row("surfaces", idList(EntityKind::Surface, c.surfaces));
      if (const std::vector<Id> volumes = curveVolumes(model, c); volumes.size() > 1)
        html += row("volumes", idList(EntityKind::Volume, volumes) + " (shared)");
      if (c.closed) html += row("closed", "yes (one vertex)");
      break;
    }
    case EntityKind::Volume: {
      const Volume& v = model.volume(entity.id);
      html += row("surfaces", idList(EntityKind::Surface, v.surfaces));
      html += row("shells", QString::number(v.shells.size()));
      std::set<Id> neighbours;  // volumes it shares surfaces with
      for (Id s : v.surfaces)
        for (Id other : model.surface(s).volumes)
          if (other != v.id) neighbours.insert(other);
      if (!neighbours.empty())
        html +=
            row("merged with", idList(EntityKind::Volume, {neighbours.begin(), neighbours.end()}));
      if (!system) break;
      const std::string prefix = displayName(EntityKind::Volume, v.id) + ":";
      bool described = false;
      for (const VolumeSweep& sweep : system->sweeps) {
        if (sweep.spec.volume != v.id) continue;
        described = true;
        html += row("sweep", "sources " + idList(EntityKind::Surface, sweep.spec.sources) +
                                 "<br>targets " + idList(EntityKind::Surface, sweep.spec.targets));
        html += row("linking sets", QString::number(sweep.linkingSets.size()));
        if (!sweep.spec.choice.empty())
          html += row("why", QString::fromStdString(sweep.spec.choice).toHtmlEscaped());
      }
      for (const std::string& reason : system->unswept)
        if (reason.rfind(prefix, 0) == 0) {
          described = true;
          html += row("unswept", QString::fromStdString(reason.substr(prefix.size()))
                                     .trimmed()
                                     .toHtmlEscaped()
                                     .replace("\n", "<br>"));
        }
      if (!described) html += row("sweep", "none designated");
      break;
    }
    case EntityKind::Vertex: {
      const Vertex& v = model.vertex(entity.id);
      html += row("point", point(v.point));
      html += row("curves", idList(EntityKind::Curve, v.curves));
      break;
    }
    default:
      break;
  }
  return html + "</table>";
}

}  // namespace iastudio::ui
