#pragma once
// The main window: the 3-D view in the centre, the model tree and the properties panel in docks,
// File/Examples/View menus. A model that fails to load is reported and the current one is kept.

#include <QMainWindow>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

class QStackedWidget;
class QAction;
class QMenu;
class QTimer;
class QUndoView;

#include "iastudio/model_solve.h"
#include "iastudio/project.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"
#include "picked_entity.h"

namespace iastudio::ui {

class VtkViewWidget;
class ModelTree;
class PropertiesPanel;
class ModelSession;
struct OpenedModel;
class SurfacePanel;
class CurvePanel;
class CurveTable;
class RatioHistogram;
class MessageDetail;
class MessagePanel;
class ConstraintsPanel;
class SolveRunner;
class SolveIndicator;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads a file or "example:NAME". On failure the error is reported (a dialog by default)
  /// and the current model stays. Returns whether the model was loaded.
  bool openModel(const QString& spec);
  /// Selects an entity in the view, the tree and the properties panel.
  void select(std::optional<PickedEntity> entity);

  /// Applies new settings through the session as an undoable edit named `text`; a refusal goes
  /// to the message panel and changes nothing.
  bool applySettings(const QString& text, const Settings& settings);
  /// A size on an entity (a volume, surface or curve), or with no entity the default size for
  /// the model; nullopt clears it. One undoable edit (main_window_sizes.cpp).
  bool setSize(std::optional<PickedEntity> entity, std::optional<double> size);
  /// The fewest intervals on a closed curve (default 3). One undoable edit.
  bool setClosedCurveMinimum(long minimum);
  /// Opens a project (.iaproj): its model (refused when the file changed) and settings.
  bool openProject(const QString& path);
  /// File > Imprint and merge: the merge runs off the GUI thread behind a progress dialog, then
  /// replaces the model as one undoable step (ModelSession::adoptMerged). False with the reason
  /// in the Messages panel when the engine refuses (overlapping volumes).
  bool imprintAndMergeVolumes();
  /// Saves the project atomically; the history becomes clean and the autosave is removed.
  bool saveProject(const QString& path);
  /// Writes the autosave now if there are edits since the last one (the timer calls it).
  bool autosaveNow();
  /// Where unsaved edits of the open model are autosaved.
  [[nodiscard]] QString autosavePath() const;
  [[nodiscard]] const QString& projectPath() const { return projectPath_; }
  /// Replace the recovery question and the close question (tests answer them).
  void setRecoveryChooser(std::function<bool(const QString&)> chooser) {
    recoveryChooser_ = std::move(chooser);
  }
  void setCloseChooser(std::function<int(const QString&)> chooser) {
    closeChooser_ = std::move(chooser);
  }
  /// Reads a settings file (the CLI's --settings format) and applies it; errors go to the panel.
  bool loadSettings(const QString& path);
  /// Writes the current settings atomically; errors go to the panel.
  bool saveSettings(const QString& path);
  /// Renders what the view shows (camera, selection, sweep overlay, highlighted row) offscreen at
  /// width x height into a PNG; errors go to the panel.
  /// `withHistogram` insets the quality histogram of the solution shown (lower right, a third of
  /// the width) when there is one.
  bool exportImage(const QString& path, int width, int height, bool withHistogram = false);
  /// Writes the current intervals for a mesher: format from the extension (.jou Cubit journal,
  /// .geo Gmsh, .json); errors (no solution yet, unwritable path) go to the panel.
  bool exportIntervalsTo(const QString& path);

  /// Designating sweeps by picking: a click toggles a surface as a source of its volume,
  /// Ctrl+click as a target. Each change is offered to the engine; until it accepts (a source and
  /// a target at least), the draft is kept and drawn.
  void setDesignating(bool on);
  void toggleSweepRole(Id surface, bool target);
  [[nodiscard]] const std::map<Id, SweepSpec>& sweepDraft() const { return draft_; }

  /// Replaces the error dialog for failed loads (tests capture messages instead of a modal box).
  void setErrorReporter(std::function<void(const QString&)> reporter);

  [[nodiscard]] const Model* model() const;
  [[nodiscard]] ModelSession* session() const { return session_.get(); }
  [[nodiscard]] SurfacePanel* surfacePanel() const { return surfacePanel_; }
  [[nodiscard]] CurvePanel* curvePanel() const { return curvePanel_; }
  [[nodiscard]] MessagePanel* messages() const { return messages_; }
  [[nodiscard]] MessageDetail* messageDetail() const { return messageDetail_; }
  [[nodiscard]] ConstraintsPanel* constraintsPanel() const { return constraints_; }
  [[nodiscard]] CurveTable* curveTable() const { return curves_; }
  [[nodiscard]] RatioHistogram* histogram() const { return histogram_; }
  [[nodiscard]] QAction* colorByRatioAction() const { return colorByRatio_; }
  [[nodiscard]] SolveRunner* solveRunner() const { return solver_; }
  [[nodiscard]] SolveIndicator* solveIndicator() const { return solveIndicator_; }
  /// The newest solution delivered (nullptr until the first solve finishes).
  [[nodiscard]] const ModelSolution* solution() const { return solution_.get(); }
  [[nodiscard]] std::optional<PickedEntity> selection() const { return selection_; }
  [[nodiscard]] VtkViewWidget* view() const { return view_; }
  [[nodiscard]] ModelTree* tree() const { return tree_; }
  [[nodiscard]] PropertiesPanel* properties() const { return properties_; }

 private:
  /// Paints the quality histogram of `intervals` into the image at `path` (lower right), its
  /// sizes times `scale` (the picture's RenderOptions::pixelScale).
  bool insetHistogram(const QString& path, const std::vector<long>& intervals, double scale);
  void closeEvent(QCloseEvent* event) override;
  void buildMenus();
  void adopt(std::unique_ptr<ModelSession> session, const QString& projectPath);
  /// Runs `job` (load, prepare) off the GUI thread behind a progress dialog with Cancel, then
  /// adopts its session. False when it failed (reported) or was cancelled.
  bool openInBackground(const QString& what, const std::function<OpenedModel()>& job,
                        const std::shared_ptr<std::atomic<bool>>& stop, const QString& projectPath);
  void offerRecovery();
  [[nodiscard]] Project currentProject() const;
  void buildInspector();
  void reportError(const QString& message);
  void refreshSelection();
  void refreshModelViews();
  void sweepAll(std::optional<Vec3> direction);
  /// View > Hide / Isolate the selection's volume, Show all volumes (main_window_volumes.cpp).
  void addVolumeActions(QMenu* view);
  /// Help > shortcuts, how to read the views, About (main_window_help.cpp).
  void addHelpMenu();
  /// View > Shaded / Transparent surfaces / Wireframe (main_window_volumes.cpp).
  void addSurfaceDisplayActions(QMenu* view);
  void addPickFilterActions(QMenu* view);
  void addLayerActions(QMenu* view);
  /// Edit > sizes (main_window_sizes.cpp).
  void addSizeActions(QMenu* edit);
  /// Gives a menu action its tooltip and status-bar text (what it does, in a sentence).
  static QAction* describe(QAction* action, const QString& what);
  /// The volume(s) of the selected entity, for hide and isolate.
  [[nodiscard]] std::vector<Id> selectedVolumes() const;
  std::set<Id> hidden_;  // volumes not drawn

  std::unique_ptr<ModelSession> session_;
  std::optional<PickedEntity> selection_;
  VtkViewWidget* view_ = nullptr;
  ModelTree* tree_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  SurfacePanel* surfacePanel_ = nullptr;
  CurvePanel* curvePanel_ = nullptr;
  MessagePanel* messages_ = nullptr;
  MessageDetail* messageDetail_ = nullptr;  // the current message in full, under the list
  QDockWidget* messagesDock_ = nullptr;
  ConstraintsPanel* constraints_ = nullptr;
  CurveTable* curves_ = nullptr;
  void connectCurveTable();
  RatioHistogram* histogram_ = nullptr;  ///< the Quality dock (main_window_quality.cpp)
  void connectHistogram();
  QAction* designate_ = nullptr;
  std::map<Id, SweepSpec> draft_;
  /// The system structure whose sweeps the view draws (0: none yet), and whether a draft was
  /// drawn over them: refreshModelViews draws the sweeps again only when either changes.
  unsigned long long overlayStructure_ = 0;
  bool overlayDrafted_ = false;
  std::vector<Id> emphasized_;  // curves of the constraint row selected in the panel
  SolveRunner* solver_ = nullptr;
  SolveIndicator* solveIndicator_ = nullptr;
  QAction* colorByRatio_ = nullptr;  ///< View > Colour curves by f
  std::vector<double> curveRatios_;  ///< drawn while colorByRatio_ is checked
  void showCurveColors();
  static constexpr double kLiveTimeLimit = 20;  ///< seconds per live solve (Solve longer: more)
  std::unique_ptr<ModelSolution> solution_;
  /// The last intervals found on this model: drawn grey while it is infeasible or a slow solve
  /// runs, so the user keeps the picture of the last good state.
  std::vector<long> lastGood_;
  QTimer* staleTimer_ = nullptr;  // greys the intervals when a solve runs past 0.2 s
  void showSolution(const ModelSolution& solution);
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  QUndoView* history_ = nullptr;
  QTimer* autosaveTimer_ = nullptr;
  bool autosaveDue_ = false;
  QString projectPath_;
  std::function<bool(const QString&)> recoveryChooser_;
  std::function<int(const QString&)> closeChooser_;
  QStackedWidget* editors_ = nullptr;
  std::function<void(const QString&)> errorReporter_;
};

}  // namespace iastudio::ui
