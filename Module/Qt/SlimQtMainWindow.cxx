// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SlimQtMainWindow.h"

#include "SlimQtFileLoader.h"
#include "SlimQtFilterController.h"
#include "SlimQtInfoPanel.h"
#include "SlimQtMessages.h"
#include "SlimQtPropertiesPanel.h"
#include "SlimQtRenderView.h"
#include "SlimQtSMP.h"
#include "SlimQtStateFile.h"
#include "SlimQtViewLayout.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkVersion.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QColorDialog>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeView>
#include <QUrl>

namespace slimqt
{
namespace
{
const int MaximumRecentFiles = 8;
const char* HelpText =
  "<h3>Getting started</h3>"
  "<p><b>Open</b> a SLIM tree (.slim2t, .slim2, .vtp), a mesh or a point cloud (.ply, .obj, "
  ".off, .stl, .xyz) with File &gt; Open (Ctrl+O), by dropping files on the window, or by "
  "naming them on the command line: <tt>slim-studio moai.slim2</tt>.</p>"
  "<p>The <b>Pipeline</b> lists what is open; the check box shows or hides an item, F2 "
  "renames, Delete removes. The selected item's <b>Properties</b> are edited, highlighted, "
  "then applied with <b>Apply</b> (or at once with Auto Apply).</p>"
  "<p><b>Filters &gt; Fit SLIM</b> on a mesh or point cloud fits a SLIM tree in the "
  "background: set its parameters and press Apply; Cancel (Esc) stops it. "
  "<b>Filters &gt; Polygonize</b> on a SLIM tree makes a triangle mesh of it.</p>"
  "<p>Mouse: left drag rotates, middle drag (or Shift+left) pans, wheel or right drag "
  "zooms. R resets the camera; View has the six axis views, the split views and camera "
  "linking; P turns on picking (click a point to see its node).</p>";
} // namespace

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
  , ThePipeline(new Pipeline(this))
  , Views(nullptr)
{
  this->setWindowTitle(tr("SLIM Studio"));
  UseThreadsThatInheritPriority(); // a fit's threads stay below the window's (SlimQtSMP.h)
  this->setAcceptDrops(true);
  this->Views = new ViewLayout(this->ThePipeline, this);
  this->setCentralWidget(this->Views);
  this->CreateDocks();
  this->Filters = new FilterController(this->ThePipeline, this->Messages, this);
  this->CreateActions();
  for (RenderView* view : this->Views->GetViews())
  {
    this->ConnectView(view);
  }
  connect(this->Views, &ViewLayout::viewAdded, this, &MainWindow::ConnectView);

  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 100);
  this->Progress->setMaximumWidth(200);
  this->Progress->hide();
  this->CancelButton = new QPushButton(tr("Cancel"), this);
  this->CancelButton->hide();
  this->statusBar()->addPermanentWidget(this->Progress);
  this->statusBar()->addPermanentWidget(this->CancelButton);
  connect(this->CancelButton, &QPushButton::clicked, this, &MainWindow::CancelFilter);
  connect(this->Filters, &FilterController::started, this, &MainWindow::OnFilterStarted);
  connect(this->Filters, &FilterController::progress, this, &MainWindow::OnFilterProgress);
  connect(this->Filters, &FilterController::finished, this, &MainWindow::OnFilterFinished);
  connect(this->Properties, &PropertiesPanel::applyRequested, this, &MainWindow::OnApply);

  QSettings settings;
  this->Properties->SetAutoApply(settings.value("autoApply", false).toBool());
  if (!this->restoreGeometry(settings.value("geometry").toByteArray()))
  {
    this->resize(1200, 800);
  }
  this->restoreState(settings.value("windowState").toByteArray());
  const QColor background =
    settings.value("background", QColor::fromRgbF(0.32, 0.34, 0.43)).value<QColor>();
  const double rgb[3] = { background.redF(), background.greenF(), background.blueF() };
  this->GetActiveView()->SetBackground(rgb);
  this->UpdateRecentMenu();
  this->statusBar()->showMessage(tr("Ready. F1 for help."));
}

MainWindow::~MainWindow()
{
  if (this->Filters->IsRunning())
  {
    this->Filters->Cancel();
    this->Filters->Wait();
  }
  // The views hold VTK objects bound to the output window's panel: let VTK print again.
  vtkOutputWindow::SetInstance(nullptr);
}

void MainWindow::CreateDocks()
{
  auto dock = [this](
                QWidget* widget, const QString& title, const char* name, Qt::DockWidgetArea area)
  {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(widget);
    this->addDockWidget(area, d);
    return d;
  };
  this->Browser = new QTreeView(this);
  this->Browser->setModel(this->ThePipeline);
  this->Browser->setHeaderHidden(true);
  this->Browser->setEditTriggers(
    QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
  this->Browser->setContextMenuPolicy(Qt::ActionsContextMenu);
  this->Browser->setSelectionMode(QAbstractItemView::SingleSelection);
  this->Properties = new PropertiesPanel(this);
  this->Info = new InfoPanel(this);
  this->Messages = new MessagesPanel(this);
  OutputWindow::Install(this->Messages);
  QDockWidget* pipeline =
    dock(this->Browser, tr("Pipeline Browser"), "PipelineDock", Qt::LeftDockWidgetArea);
  QDockWidget* properties =
    dock(this->Properties, tr("Properties"), "PropertiesDock", Qt::LeftDockWidgetArea);
  this->splitDockWidget(pipeline, properties, Qt::Vertical);
  this->resizeDocks({ pipeline, properties }, { 150, 500 }, Qt::Vertical);
  this->resizeDocks({ pipeline }, { 320 }, Qt::Horizontal);
  QDockWidget* info =
    dock(this->Info, tr("Information"), "InformationDock", Qt::RightDockWidgetArea);
  this->resizeDocks({ info }, { 260 }, Qt::Horizontal);
  QDockWidget* messages =
    dock(this->Messages, tr("Messages"), "MessagesDock", Qt::BottomDockWidgetArea);
  this->resizeDocks({ messages }, { 110 }, Qt::Vertical);
  connect(this->Browser->selectionModel(),
    &QItemSelectionModel::currentChanged,
    this,
    &MainWindow::OnSelectionChanged);
  connect(this->ThePipeline,
    &Pipeline::itemChanged,
    this,
    [this](PipelineItem* item)
    {
      if (item == this->GetSelectedItem())
      {
        this->Info->SetItem(item);
      }
    });
  connect(this->Messages,
    &MessagesPanel::messageAdded,
    this,
    [this, messages](int level, const QString& text)
    {
      if (level == MessagesPanel::Error)
      {
        messages->show();
        messages->raise();
        this->statusBar()->showMessage(text.section('\n', 0, 0), 10000);
      }
    });
  connect(this->Info->MeasurePasses,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      for (RenderView* view : this->Views->GetViews())
      {
        view->SetMeasurePasses(on);
      }
    });
}

void MainWindow::ConnectView(RenderView* view)
{
  connect(view,
    &RenderView::frameRendered,
    this,
    [this, view](const FrameStats& stats)
    {
      if (view == this->GetActiveView())
      {
        this->Info->ShowStats(stats);
      }
    });
  connect(view,
    &RenderView::picked,
    this,
    [this](const PickResult& pick) { this->Info->ShowPick(pick); });
  if (this->PickAction)
  {
    view->SetPickingEnabled(this->PickAction->isChecked());
    connect(this->PickAction, &QAction::toggled, view, &RenderView::SetPickingEnabled);
  }
  view->SetMeasurePasses(this->Info->MeasurePasses->isChecked());
  view->SetLegendItem(this->GetSelectedItem());
}

void MainWindow::CreateActions()
{
  auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, auto slot)
  {
    QAction* a = menu->addAction(text);
    a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  QAction* open = add(file, tr("&Open..."), QKeySequence::Open, [this]() { this->OpenDialog(); });
  this->RecentMenu = file->addMenu(tr("Recent Files"));
  file->addSeparator();
  add(file,
    tr("&Load State..."),
    QKeySequence(tr("Ctrl+L")),
    [this]()
    {
      const QString path =
        QFileDialog::getOpenFileName(this, tr("Load State"), QString(), tr("State (*.json)"));
      if (!path.isEmpty())
      {
        this->LoadState(path);
      }
    });
  add(file,
    tr("&Save State..."),
    QKeySequence::Save,
    [this]()
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Save State"), QString(), tr("State (*.json)"));
      if (!path.isEmpty())
      {
        this->SaveState(path);
      }
    });
  QAction* shot = add(file,
    tr("Save Screens&hot..."),
    QKeySequence(tr("Ctrl+Shift+S")),
    [this]() { this->ScreenshotDialog(); });
  file->addSeparator();
  add(file, tr("E&xit"), QKeySequence::Quit, [this]() { this->close(); });

  QMenu* edit = this->menuBar()->addMenu(tr("&Edit"));
  QAction* del = add(edit,
    tr("&Delete"),
    QKeySequence::Delete,
    [this]() { this->DeleteItem(this->GetSelectedItem()); });
  QAction* rename = add(edit,
    tr("&Rename"),
    QKeySequence(Qt::Key_F2),
    [this]()
    {
      if (PipelineItem* item = this->GetSelectedItem())
      {
        this->Browser->edit(this->ThePipeline->IndexOf(item));
      }
    });
  add(edit, tr("&Apply"), QKeySequence(tr("Ctrl+Return")), [this]() { this->Properties->Apply(); });
  QAction* autoApply = edit->addAction(tr("Auto Apply"));
  autoApply->setCheckable(true);
  autoApply->setChecked(this->Properties->GetAutoApply());
  connect(autoApply, &QAction::toggled, this->Properties, &PropertiesPanel::SetAutoApply);
  this->Browser->addAction(rename);
  this->Browser->addAction(del);

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  QAction* reset = add(view,
    tr("&Reset Camera"),
    QKeySequence(Qt::Key_R),
    [this]() { this->GetActiveView()->ResetCamera(); });
  QMenu* axes = view->addMenu(tr("Axis Views"));
  const char* names[] = { "+X", "-X", "+Y", "-Y", "+Z", "-Z" };
  for (int i = 0; i < 6; ++i)
  {
    add(axes,
      tr("Look Down %1").arg(names[i]),
      QKeySequence(QStringLiteral("Ctrl+%1").arg(i + 1)),
      [this, i]() { this->GetActiveView()->SetAxisView(i); });
  }
  this->ParallelAction = add(view,
    tr("&Parallel Projection"),
    QKeySequence(tr("Ctrl+Shift+P")),
    [this](bool on) { this->GetActiveView()->SetParallelProjection(on); });
  this->ParallelAction->setCheckable(true);
  this->AxesAction = add(view,
    tr("Orientation &Axes"),
    QKeySequence(),
    [this](bool on) { this->GetActiveView()->SetOrientationAxesVisible(on); });
  this->AxesAction->setCheckable(true);
  this->AxesAction->setChecked(true);
  add(view, tr("&Background..."), QKeySequence(), [this]() { this->BackgroundDialog(); });
  this->PickAction = add(view, tr("&Pick"), QKeySequence(Qt::Key_P), [](bool) {});
  this->PickAction->setCheckable(true);
  view->addSeparator();
  add(view,
    tr("Split &Horizontally"),
    QKeySequence(tr("Ctrl+Shift+H")),
    [this]() { this->Views->Split(Qt::Horizontal); });
  add(view,
    tr("Split &Vertically"),
    QKeySequence(tr("Ctrl+Shift+V")),
    [this]() { this->Views->Split(Qt::Vertical); });
  add(view,
    tr("&Close View"),
    QKeySequence(tr("Ctrl+Shift+W")),
    [this]() { this->Views->CloseActiveView(); });
  this->LinkAction = add(view,
    tr("&Link Cameras"),
    QKeySequence(tr("Ctrl+Shift+L")),
    [this](bool on) { this->Views->SetCamerasLinked(on); });
  this->LinkAction->setCheckable(true);
  view->addSeparator();
  for (QDockWidget* d : this->findChildren<QDockWidget*>())
  {
    view->addAction(d->toggleViewAction());
  }

  QMenu* filters = this->menuBar()->addMenu(tr("F&ilters"));
  QAction* fit = add(filters,
    tr("&Fit SLIM"),
    QKeySequence(tr("Ctrl+F")),
    [this]() { this->AddFitFilter(this->GetSelectedItem()); });
  add(filters,
    tr("&Polygonize"),
    QKeySequence(tr("Ctrl+G")),
    [this]() { this->AddPolygonizeFilter(this->GetSelectedItem()); });
  add(filters, tr("&Cancel"), QKeySequence(Qt::Key_Escape), [this]() { this->CancelFilter(); });

  QMenu* help = this->menuBar()->addMenu(tr("&Help"));
  add(help, tr("&Getting Started"), QKeySequence::HelpContents, [this]() { this->ShowHelp(); });
  add(help, tr("&About SLIM Studio"), QKeySequence(), [this]() { this->ShowAbout(); });

  QToolBar* bar = this->addToolBar(tr("Main"));
  bar->setObjectName("MainToolBar");
  for (QAction* a :
    { open, shot, del, reset, this->ParallelAction, this->PickAction, fit, this->LinkAction })
  {
    bar->addAction(a);
  }
  connect(this->Views,
    &ViewLayout::activeViewChanged,
    this,
    [this](RenderView* v)
    {
      this->ParallelAction->setChecked(v->GetParallelProjection());
      this->AxesAction->setChecked(v->GetOrientationAxesVisible());
      this->Info->ShowStats(v->GetLastStats());
    });
}

RenderView* MainWindow::GetActiveView() const
{
  return this->Views->GetActiveView();
}

PipelineItem* MainWindow::OpenFile(const QString& path)
{
  const QString absolute = QFileInfo(path).absoluteFilePath();
  this->statusBar()->showMessage(tr("Reading %1...").arg(absolute));
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const LoadResult result = LoadFile(absolute);
  QApplication::restoreOverrideCursor();
  if (!result.Output)
  {
    this->Messages->Post(MessagesPanel::Error, tr("Cannot open %1").arg(result.Error));
    return nullptr;
  }
  PipelineItem* item = this->ThePipeline->AddItem(
    QFileInfo(absolute).fileName(), result.Kind, result.Output, nullptr, absolute);
  this->AddRecentFile(absolute);
  this->Select(item);
  this->Messages->Post(MessagesPanel::Info,
    tr("Opened %1: %2, %3 points")
      .arg(absolute, KindName(result.Kind))
      .arg(result.Output->GetNumberOfPoints()));
  this->statusBar()->showMessage(tr("Opened %1").arg(absolute), 5000);
  return item;
}

void MainWindow::OpenDialog()
{
  QSettings settings;
  const QStringList paths = QFileDialog::getOpenFileNames(
    this, tr("Open"), settings.value("lastDirectory").toString(), FileDialogFilter());
  for (const QString& path : paths)
  {
    settings.setValue("lastDirectory", QFileInfo(path).absolutePath());
    this->OpenFile(path);
  }
}

void MainWindow::AddRecentFile(const QString& path)
{
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > MaximumRecentFiles)
  {
    recent.removeLast();
  }
  settings.setValue("recentFiles", recent);
  this->UpdateRecentMenu();
}

QStringList MainWindow::GetRecentFiles() const
{
  return QSettings().value("recentFiles").toStringList();
}

void MainWindow::UpdateRecentMenu()
{
  this->RecentMenu->clear();
  const QStringList recent = this->GetRecentFiles();
  for (int i = 0; i < recent.size(); ++i)
  {
    const QString path = recent[i];
    QAction* a = this->RecentMenu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(path));
    connect(a, &QAction::triggered, this, [this, path]() { this->OpenFile(path); });
  }
  this->RecentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls())
  {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event)
{
  for (const QUrl& url : event->mimeData()->urls())
  {
    if (url.isLocalFile())
    {
      this->OpenFile(url.toLocalFile());
    }
  }
  event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  QSettings settings;
  settings.setValue("geometry", this->saveGeometry());
  settings.setValue("windowState", this->saveState());
  settings.setValue("autoApply", this->Properties->GetAutoApply());
  double bg[3];
  this->GetActiveView()->GetBackground(bg);
  settings.setValue("background", QColor::fromRgbF(bg[0], bg[1], bg[2]));
  QMainWindow::closeEvent(event);
}

void MainWindow::Select(PipelineItem* item)
{
  this->Browser->setCurrentIndex(this->ThePipeline->IndexOf(item));
  this->OnSelectionChanged();
}

PipelineItem* MainWindow::GetSelectedItem() const
{
  return this->ThePipeline->ItemFromIndex(this->Browser->currentIndex());
}

void MainWindow::OnSelectionChanged()
{
  PipelineItem* item = this->GetSelectedItem();
  if (item != this->Properties->GetItem())
  {
    this->Properties->SetItem(item);
  }
  this->Info->SetItem(item);
  for (RenderView* view : this->Views->GetViews())
  {
    view->SetLegendItem(item);
  }
}

void MainWindow::DeleteItem(PipelineItem* item)
{
  if (!item)
  {
    return;
  }
  if (this->Filters->IsRunning() && this->Filters->GetRunningItem())
  {
    for (PipelineItem* p = this->Filters->GetRunningItem(); p; p = p->Parent)
    {
      if (p == item)
      {
        this->Messages->Post(MessagesPanel::Warning,
          tr("%1 is in use by the running filter: cancel it first").arg(item->Name));
        return;
      }
    }
  }
  PipelineItem* parent = item->Parent;
  if (this->Properties->GetItem() == item)
  {
    this->Properties->SetItem(nullptr);
  }
  if (parent)
  {
    // The input shows again where the filter showed.
    this->ThePipeline->SetVisibleWhereShown(parent, true, item);
  }
  this->ThePipeline->RemoveItem(item);
  this->OnSelectionChanged();
}

PipelineItem* MainWindow::AddFitFilter(PipelineItem* input)
{
  PipelineItem* item = this->Filters->AddFit(input);
  if (item)
  {
    this->Browser->expand(this->ThePipeline->IndexOf(input));
    this->Select(item);
  }
  return item;
}

PipelineItem* MainWindow::AddPolygonizeFilter(PipelineItem* input)
{
  PipelineItem* item = this->Filters->AddPolygonize(input);
  if (item)
  {
    this->Browser->expand(this->ThePipeline->IndexOf(input));
    this->Select(item);
  }
  return item;
}

void MainWindow::OnApply(PipelineItem* item,
  const DisplaySettings& display,
  const FitSettings& fit,
  const PolygonizeSettings& poly)
{
  if (display != item->Display)
  {
    this->ThePipeline->SetDisplay(item, display);
  }
  this->Filters->Apply(item, fit, poly);
}

void MainWindow::OnFilterStarted(PipelineItem*, const QString& what)
{
  this->Progress->setValue(0);
  this->Progress->show();
  this->CancelButton->show();
  this->statusBar()->showMessage(tr("Running %1...").arg(what));
}

void MainWindow::OnFilterProgress(double fraction)
{
  this->Progress->setValue(static_cast<int>(fraction * 100.0 + 0.5));
  emit this->filterProgress(fraction);
}

void MainWindow::OnFilterFinished(PipelineItem* item, bool ok, const QString& summary)
{
  this->Progress->hide();
  this->CancelButton->hide();
  if (item && this->Properties->GetItem() == item)
  {
    this->Properties->Reset();
  }
  this->statusBar()->showMessage(summary, 8000);
  emit this->filterFinished(ok);
}

void MainWindow::CancelFilter()
{
  this->Filters->Cancel();
}

bool MainWindow::IsFilterRunning() const
{
  return this->Filters->IsRunning();
}

void MainWindow::WaitForFilter()
{
  this->Filters->Wait();
}

bool MainWindow::ApplyNow(PipelineItem* item)
{
  if (!item->IsFilter() || !item->Parent || !item->Parent->Output)
  {
    return false;
  }
  // Without an output, Apply always runs the filter.
  item->Output = nullptr;
  if (!this->Filters->Apply(item, item->Fit, item->Poly))
  {
    return false;
  }
  this->WaitForFilter();
  return item->HasOutput();
}

bool MainWindow::SaveScreenshot(const QString& path, int width, int height)
{
  vtkSmartPointer<vtkImageData> image = this->GetActiveView()->Screenshot(width, height);
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height)
  {
    this->Messages->Post(MessagesPanel::Error,
      tr("Screenshot %1: the view rendered %2 x %3, not %4 x %5")
        .arg(path)
        .arg(dims[0])
        .arg(dims[1])
        .arg(width)
        .arg(height));
    return false;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  const QByteArray name = path.toLocal8Bit();
  writer->SetFileName(name.constData());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    this->Messages->Post(
      MessagesPanel::Error, tr("Screenshot %1: cannot write the file").arg(path));
    return false;
  }
  this->Messages->Post(
    MessagesPanel::Info, tr("Screenshot %1 (%2 x %3)").arg(path).arg(width).arg(height));
  return true;
}

void MainWindow::ScreenshotDialog()
{
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Save Screenshot"));
  auto* form = new QFormLayout(&dialog);
  const int* size = this->GetActiveView()->GetRenderWindow()->GetSize();
  auto* w = new QSpinBox(&dialog);
  auto* h = new QSpinBox(&dialog);
  for (QSpinBox* box : { w, h })
  {
    box->setRange(16, 16384);
  }
  w->setValue(size[0]);
  h->setValue(size[1]);
  form->addRow(tr("Width"), w);
  form->addRow(tr("Height"), h);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted)
  {
    return;
  }
  const QString path =
    QFileDialog::getSaveFileName(this, tr("Save Screenshot"), QString(), tr("PNG (*.png)"));
  if (!path.isEmpty())
  {
    this->SaveScreenshot(path, w->value(), h->value());
  }
}

void MainWindow::BackgroundDialog()
{
  double bg[3];
  this->GetActiveView()->GetBackground(bg);
  const QColor c =
    QColorDialog::getColor(QColor::fromRgbF(bg[0], bg[1], bg[2]), this, tr("Background"));
  if (c.isValid())
  {
    const double rgb[3] = { c.redF(), c.greenF(), c.blueF() };
    this->GetActiveView()->SetBackground(rgb);
  }
}

bool MainWindow::SaveState(const QString& path)
{
  QString error;
  if (!StateFile::Save(this, path, &error))
  {
    this->Messages->Post(MessagesPanel::Error, tr("Save state %1: %2").arg(path, error));
    return false;
  }
  this->Messages->Post(MessagesPanel::Info, tr("Saved state %1").arg(path));
  return true;
}

bool MainWindow::LoadState(const QString& path)
{
  if (this->Filters->IsRunning())
  {
    this->Filters->Cancel();
    this->Filters->Wait();
  }
  QString error;
  this->Properties->SetItem(nullptr);
  if (!StateFile::Load(this, path, &error))
  {
    this->Messages->Post(MessagesPanel::Error, tr("Load state %1: %2").arg(path, error));
    return false;
  }
  this->Messages->Post(MessagesPanel::Info, tr("Loaded state %1").arg(path));
  return true;
}

QString MainWindow::AboutText() const
{
  QString gl = tr("(no OpenGL context yet)");
  vtkGenericOpenGLRenderWindow* window = this->GetActiveView()->GetRenderWindow();
  if (this->GetActiveView()->GetWidget()->isValid())
  {
    this->GetActiveView()->GetWidget()->makeCurrent();
    QStringList lines;
    for (const QString& line : QString::fromUtf8(window->ReportCapabilities()).split('\n'))
    {
      if (line.startsWith("OpenGL vendor") || line.startsWith("OpenGL renderer") ||
        line.startsWith("OpenGL version"))
      {
        lines << line.trimmed().toHtmlEscaped();
      }
    }
    gl = lines.join("<br>");
  }
  return tr("<h3>SLIM Studio</h3><p>Direct GPU ray casting of SLIM implicit surfaces.</p>"
            "<p>VTK %1<br>Qt %2 (built with %3)<br>%4</p>")
    .arg(QString::fromUtf8(vtkVersion::GetVTKVersion()),
      QString::fromUtf8(qVersion()),
      QStringLiteral(QT_VERSION_STR),
      gl);
}

void MainWindow::ShowAbout()
{
  QMessageBox::about(this, tr("About SLIM Studio"), this->AboutText());
}

void MainWindow::ShowHelp()
{
  QMessageBox::information(this, tr("Getting Started"), tr(HelpText));
}

void MainWindow::ShowHelpOnFirstRun()
{
  QSettings settings;
  if (!settings.value("helpShown", false).toBool())
  {
    settings.setValue("helpShown", true);
    QTimer::singleShot(500, this, [this]() { this->ShowHelp(); });
  }
}
} // namespace slimqt
