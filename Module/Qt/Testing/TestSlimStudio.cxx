// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// SLIM Studio through its main window, as a user drives it: files opened by the same code
// as File > Open, Apply, fits in the worker thread (progress, Cancel, event-loop latency),
// state files, split views with linked cameras, bad files, picking, screenshots. Each
// function is one ctest test under Xvfb (Module/Qt/Testing/CMakeLists.txt).
#include "SlimQtFileLoader.h"
#include "SlimQtInfoPanel.h"
#include "SlimQtMainWindow.h"
#include "SlimQtMessages.h"
#include "SlimQtPropertiesPanel.h"
#include "SlimQtRenderView.h"
#include "SlimQtRepresentation.h"
#include "SlimQtViewLayout.h"
#include "slimStudioTestUtilities.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSLIMMapper.h"
#include "vtkSLIMTorusSource.h"
#include "vtkSLIMTree.h"
#include "vtkSLIMTreeCut.h"
#include "vtkTesting.h"
#include "vtkTrivialProducer.h"
#include "vtkVersion.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonDocument>
#include <QPushButton>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <QTreeView>

#include <cmath>

using namespace slimstudiotest;
using slimqt::ItemKind;
using slimqt::MainWindow;
using slimqt::PipelineItem;
using slimqt::RenderView;

class TestSlimStudio : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<MainWindow> Window;

  /** A shown main window whose (single) view is `w` x `h` pixels. */
  MainWindow* NewWindow(int w = 200, int h = 200)
  {
    this->Window = std::make_unique<MainWindow>();
    this->Window->resize(1100, 760);
    this->Window->show();
    if (!QTest::qWaitForWindowExposed(this->Window.get()))
    {
      qWarning("the main window was not exposed");
    }
    this->Window->GetActiveView()->GetWidget()->setFixedSize(w, h);
    Spin(100);
    return this->Window.get();
  }

  /** A torus point cloud of `n` points with exact normals, added as a source. */
  PipelineItem* AddTorusPoints(vtkIdType n)
  {
    vtkNew<vtkSLIMTorusSource> torus;
    torus->SetNumberOfPoints(n);
    torus->SetSeed(3);
    torus->Update();
    vtkSmartPointer<vtkPolyData> points = torus->GetOutput();
    return this->Window->GetPipeline()->AddItem("torus points", ItemKind::PointCloud, points);
  }

  static bool WaitFit(MainWindow* w, int ms = 120000)
  {
    QElapsedTimer t;
    t.start();
    while (w->IsFilterRunning() && t.elapsed() < ms)
    {
      QApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    Spin(50);
    return !w->IsFilterRunning();
  }

  /** The pipeline as a comparable string: items, parents, kinds, outputs, visibility, fit. */
  static QString Describe(MainWindow* w)
  {
    QStringList s;
    for (PipelineItem* item : w->GetPipeline()->Items())
    {
      s << QStringLiteral("%1:%2 parent %3 kind %4 output %5 (%6 points) visible %7 fit %8")
             .arg(item->Id)
             .arg(item->Name)
             .arg(item->Parent ? item->Parent->Id : 0)
             .arg(int(item->Kind))
             .arg(quintptr(item->Output.Get()))
             .arg(item->Output ? item->Output->GetNumberOfPoints() : 0)
             .arg(w->GetPipeline()->IsVisible(item))
             .arg(
               QString::fromUtf8(QJsonDocument(item->Fit.ToJson()).toJson(QJsonDocument::Compact)));
    }
    return s.join('\n');
  }

private slots:
  void init() { slimqt::OutputWindow::Install(nullptr); }
  void cleanup()
  {
    this->Window.reset();
    Spin(20);
  }

  // File > Open's code path on the authors' moai, Apply, the view against a baseline.
  void OpenMoaiMatchesBaseline()
  {
    const QString moai = SharedFile("data/slim/moai_0.02.slim2");
    if (moai.isEmpty())
    {
      QSKIP("the shared moai (SLIM_SHARED_DIR/data/slim/moai_0.02.slim2) is absent");
    }
    MainWindow* w = this->NewWindow();
    PipelineItem* item = w->OpenFile(moai);
    QVERIFY(item);
    QCOMPARE(item->Kind, ItemKind::Tree);
    QCOMPARE(w->GetSelectedItem(), item);
    QVERIFY(w->GetInfo()->ItemText().contains("nodes:"));
    w->GetProperties()->Apply();
    RenderView* view = w->GetActiveView();
    view->SetOrientationAxesVisible(false);
    view->ResetCamera();
    Spin(100);
    vtkSmartPointer<vtkImageData> image = view->Grab();
    int dims[3];
    image->GetDimensions(dims);
    QCOMPARE(dims[0], 200);
    QCOMPARE(dims[1], 200);
    QVERIFY2(CoveredPixels(image) > 4000, "the moai covers part of the view");
    QVERIFY(view->GetLastStats().DrawnNodes > 1000);

    vtkNew<vtkTesting> testing;
    const QByteArray baseline =
      QDir(Env("SLIM_STUDIO_BASELINES")).filePath("TestSlimStudioMoai.png").toLocal8Bit();
    const QByteArray temp = Env("SLIM_STUDIO_OUTPUT").toLocal8Bit();
    for (const char* arg : { "-V", baseline.constData(), "-T", temp.constData() })
    {
      testing->AddArgument(arg);
    }
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(image);
    QCOMPARE(testing->RegressionTest(producer, 0.15), int(vtkTesting::PASSED));
  }

  // Trees, meshes and point clouds open with the right mapper; recent files remember them.
  void OpenKindsAndRecentFiles()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    PipelineItem* cloud = w->OpenFile(DataFile("torus.xyz"));
    QVERIFY(tree && cloud);
    QCOMPARE(tree->Kind, ItemKind::Tree);
    QCOMPARE(cloud->Kind, ItemKind::PointCloud);
    QCOMPARE(vtkSLIMTree::GetNumberOfNodes(tree->Output), vtkIdType(780));
    QCOMPARE(cloud->Output->GetNumberOfPoints(), vtkIdType(2000));
    RenderView* view = w->GetActiveView();
    QVERIFY(view->GetRepresentation(tree)->GetSLIMMapper());
    QVERIFY(!view->GetRepresentation(cloud)->GetSLIMMapper());
    const QStringList recent = w->GetRecentFiles();
    QVERIFY(recent.size() >= 2);
    QCOMPARE(recent[0], QFileInfo(DataFile("torus.xyz")).absoluteFilePath());
    // An OBJ mesh written here keeps its faces.
    const QString obj = OutputFile("tetra.obj");
    QFile f(obj);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    f.close();
    PipelineItem* mesh = w->OpenFile(obj);
    QVERIFY(mesh);
    QCOMPARE(mesh->Kind, ItemKind::Mesh);
    QCOMPARE(mesh->Output->GetNumberOfPolys(), vtkIdType(4));
    // Eye toggle, rename and delete through the browser's model.
    auto* model = w->GetPipeline();
    QVERIFY(model->setData(model->IndexOf(tree), Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(!view->GetRepresentation(tree)->GetActor()->GetVisibility());
    QVERIFY(model->setData(model->IndexOf(tree), "renamed", Qt::EditRole));
    QCOMPARE(tree->Name, QString("renamed"));
    w->DeleteItem(mesh);
    QCOMPARE(int(model->Items().size()), 2);
  }

  // Missing, damaged and unknown files: a message each, the window keeps working.
  void BadFilesGiveMessages()
  {
    MainWindow* w = this->NewWindow();
    const QString garbage = OutputFile("garbage.slim2t");
    QFile f(garbage);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("this is not a tree\n\x01\x02\x03");
    f.close();
    const QString ply = OutputFile("truncated.ply");
    QFile p(ply);
    QVERIFY(p.open(QIODevice::WriteOnly));
    p.write("ply\nformat ascii 1.0\nelement vertex 100\nproperty float x\nend_header\n1\n2\n");
    p.close();
    const int errors = w->GetMessages()->Count(slimqt::MessagesPanel::Error);
    for (const QString& bad :
      { OutputFile("does-not-exist.vtp"), garbage, ply, OutputFile("x.unknown") })
    {
      QVERIFY2(!w->OpenFile(bad), qPrintable(bad));
    }
    Spin(50);
    QVERIFY(w->GetMessages()->Count(slimqt::MessagesPanel::Error) >= errors + 4);
    QVERIFY(w->GetMessages()->Text().contains("does-not-exist.vtp: no such file"));
    QVERIFY(w->GetMessages()->Text().contains("garbage.slim2t"));
    QVERIFY(w->GetPipeline()->Items().empty());
    QVERIFY(w->OpenFile(DataFile("torus.vtp")));
    Spin(50);
    QVERIFY(CoveredPixels(w->GetActiveView()->Grab()) > 1000);
  }

  // Edits are pending until Apply, Reset drops them, Auto Apply applies at once.
  void ApplyResetSemantics()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    slimqt::PropertiesPanel* panel = w->GetProperties();
    vtkSLIMMapper* mapper = w->GetActiveView()->GetRepresentation(tree)->GetSLIMMapper();
    QVERIFY(!panel->HasPendingChanges());
    panel->DisplayMode->setCurrentIndex(vtkSLIMMapper::NORMAL);
    QVERIFY(panel->HasPendingChanges());
    QVERIFY(panel->DisplayMode->styleSheet().contains("background"));
    QCOMPARE(mapper->GetDisplayMode(), int(vtkSLIMMapper::SHADED));
    panel->Reset();
    QCOMPARE(panel->DisplayMode->currentIndex(), int(vtkSLIMMapper::SHADED));
    QVERIFY(panel->DisplayMode->styleSheet().isEmpty());
    panel->DisplayMode->setCurrentIndex(vtkSLIMMapper::LEVEL);
    panel->ColorArray->setCurrentIndex(panel->ColorArray->findText("Error"));
    panel->CutMode->setCurrentIndex(1);
    panel->Level->setValue(2);
    panel->ApplyButton->click();
    QVERIFY(!panel->HasPendingChanges());
    QCOMPARE(mapper->GetDisplayMode(), int(vtkSLIMMapper::LEVEL));
    QVERIFY(mapper->GetScalarVisibility());
    QCOMPARE(QString(mapper->GetArrayName()), QString("Error"));
    QCOMPARE(mapper->GetTreeCut()->GetLevel(), 2);
    // The blend of hits' gate: applied to the mapper, kept in the settings (the state file's
    // JSON), and only editable for the blend of hits.
    QCOMPARE(mapper->GetHitsBlendGate(), 0.0);
    QVERIFY(panel->HitsBlendGate->isEnabled());
    panel->HitsBlendGate->setValue(0.5);
    QVERIFY(panel->HasPendingChanges());
    panel->ApplyButton->click();
    QCOMPARE(mapper->GetHitsBlendGate(), 0.5);
    QCOMPARE(slimqt::DisplaySettings::FromJson(tree->Display.ToJson()).HitsBlendGate, 0.5);
    panel->BlendMode->setCurrentIndex(vtkSLIMMapper::BLEND_FUNCTIONS);
    QVERIFY(!panel->HitsBlendGate->isEnabled());
    panel->Reset();
    QVERIFY(panel->HitsBlendGate->isEnabled());
    panel->SetAutoApply(true);
    panel->DisplayMode->setCurrentIndex(vtkSLIMMapper::SHADED);
    QVERIFY(!panel->HasPendingChanges());
    QCOMPARE(mapper->GetDisplayMode(), int(vtkSLIMMapper::SHADED));
    Spin(50);
    QVERIFY(w->GetActiveView()->GetLastStats().DrawnNodes > 0);
  }

  // Fit SLIM on Data/torus.xyz: progress reaches 100%; with sharp features off (on by
  // default, as vtkSLIMFitter's) the tree is Data/torus.vtp's.
  void FitTorusReachesFullProgress()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* cloud = w->OpenFile(DataFile("torus.xyz"));
    QVERIFY(cloud);
    PipelineItem* fit = w->AddFitFilter(cloud);
    QVERIFY(fit);
    QVERIFY(!fit->HasOutput());
    QCOMPARE(w->GetSelectedItem(), fit);
    QVERIFY(fit->Fit.SharpFeatures);
    QVERIFY(w->GetProperties()->SharpFeatures->isChecked());
    slimqt::FitSettings smooth = fit->Fit;
    smooth.SharpFeatures = false; // Data/torus.vtp is the smooth fit (Data/README.md)
    w->GetProperties()->Edit(smooth);
    QVERIFY(w->GetProperties()->ApplyButton->isEnabled());
    double highest = -1.0;
    int reports = 0;
    connect(w,
      &MainWindow::filterProgress,
      [&](double f)
      {
        highest = std::max(highest, f);
        ++reports;
      });
    QSignalSpy done(w, &MainWindow::filterFinished);
    w->GetProperties()->Apply();
    QVERIFY(WaitFit(w));
    QCOMPARE(done.count(), 1);
    QCOMPARE(done.at(0).at(0).toBool(), true);
    QCOMPARE(highest, 1.0);
    QVERIFY(reports >= 2);
    QVERIFY(fit->IsTree());
    QCOMPARE(vtkSLIMTree::GetNumberOfNodes(fit->Output), vtkIdType(780)); // Data/README.md
    QCOMPARE(vtkSLIMTree::GetNumberOfLeaves(fit->Output), vtkIdType(560));
    QVERIFY(!w->GetPipeline()->IsVisible(cloud));
    QVERIFY(w->GetActiveView()->GetRepresentation(fit)->GetSLIMMapper());
    Spin(50);
    QVERIFY(CoveredPixels(w->GetActiveView()->Grab()) > 1000);
  }

  // Cancel during a long fit: the pipeline is exactly as before Apply.
  void FitCancelLeavesPipeline()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* cloud = this->AddTorusPoints(400000);
    PipelineItem* fit = w->AddFitFilter(cloud);
    QVERIFY(fit);
    const QString before = Describe(w);
    QSignalSpy done(w, &MainWindow::filterFinished);
    QSignalSpy progress(w, &MainWindow::filterProgress);
    w->GetProperties()->Apply();
    QVERIFY(w->IsFilterRunning());
    QVERIFY(progress.wait(30000));
    w->CancelFilter();
    QVERIFY(WaitFit(w));
    QCOMPARE(done.count(), 1);
    QCOMPARE(done.at(0).at(0).toBool(), false);
    QCOMPARE(Describe(w), before);
    QVERIFY(w->GetMessages()->Text().contains("cancelled"));
    QVERIFY(w->GetProperties()->ApplyButton->isEnabled());
  }

  // The event loop keeps turning during a fit: a 10 ms timer never waits 100 ms (the
  // same probe without a fit first, for comparison), and the view still renders.
  void FitKeepsEventLoopResponsive()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* cloud = this->AddTorusPoints(150000);
    PipelineItem* fit = w->AddFitFilter(cloud);
    Spin(100);
    QElapsedTimer clock;
    qint64 last = 0;
    qint64 worst = 0;
    int ticks = 0;
    QTimer probe;
    probe.setInterval(10);
    connect(&probe,
      &QTimer::timeout,
      [&]()
      {
        const qint64 now = clock.elapsed();
        if (now - last > 100)
        {
          qInfo("gap of %lld ms ending at %lld ms", now - last, now);
        }
        worst = std::max(worst, now - last);
        last = now;
        ++ticks;
      });
    clock.start();
    probe.start();
    Spin(500);
    const qint64 idleWorst = worst;
    // Until the fit's end is announced: the first frame of the new tree (shader builds)
    // comes after, as any render would.
    bool finished = false;
    qint64 fitWorst = -1;
    connect(w,
      &MainWindow::filterFinished,
      [&]()
      {
        finished = true;
        fitWorst = worst;
      });
    w->GetProperties()->Apply();
    worst = 0;
    last = clock.elapsed();
    const qint64 started = last;
    while (!finished && clock.elapsed() < 120000)
    {
      QApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    probe.stop();
    const qint64 ms = clock.elapsed() - started;
    QVERIFY2(finished, "the fit finished");
    QVERIFY(WaitFit(w));
    // The same probe as long again (at most 3 s) with no fit: what the machine itself
    // gives (other processes' load). On a shared, overloaded machine the bound is twice
    // that, never less than 100 ms; a fit run in the GUI thread would stall it for seconds.
    Spin(200);
    worst = 0;
    last = clock.elapsed();
    probe.start();
    Spin(static_cast<int>(std::min<qint64>(ms, 3000)));
    probe.stop();
    const qint64 idleAfter = worst;
    const qint64 bound = std::max<qint64>(100, 2 * std::max(idleWorst, idleAfter));
    qInfo("fit of 150,000 points: %lld ms; largest gap of a 10 ms timer: %lld ms during the "
          "fit, %lld / %lld ms without one (before / after, %d ticks); bound %lld ms",
      ms,
      fitWorst,
      idleWorst,
      idleAfter,
      ticks,
      bound);
    QVERIFY2(ms > 300, "the fit lasted long enough to measure");
    QVERIFY(fit->IsTree());
    QVERIFY2(fitWorst <= bound, qPrintable(QString("largest event-loop gap %1 ms").arg(fitWorst)));
  }

  // The view renders and follows drags while a fit runs.
  void ViewInteractiveDuringFit()
  {
    MainWindow* w = this->NewWindow();
    QVERIFY2(w->OpenFile(DataFile("torus.vtp")), qPrintable(w->GetMessages()->Text()));
    PipelineItem* cloud = this->AddTorusPoints(150000);
    w->GetPipeline()->SetVisible(cloud, false);
    w->AddFitFilter(cloud);
    RenderView* view = w->GetActiveView();
    Spin(100);
    w->GetProperties()->Apply();
    QVERIFY(w->IsFilterRunning());
    int frames = 0;
    connect(view, &RenderView::frameRendered, [&frames]() { ++frames; });
    double before[3];
    view->GetCamera()->GetPosition(before);
    Drag(view->GetWidget(), QPoint(100, 100), QPoint(150, 120), 4);
    Spin(50);
    const bool stillFitting = w->IsFilterRunning();
    double after[3];
    view->GetCamera()->GetPosition(after);
    QVERIFY(WaitFit(w));
    QVERIFY2(stillFitting, "the drag ended before the fit");
    QVERIFY(frames >= 4);
    QVERIFY(vtkMath::Distance2BetweenPoints(before, after) > 1e-6);
  }

  // A fit of bad data (too few points) says why, in the messages, and changes nothing.
  void FitOfBadDataSaysWhy()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* cloud = this->AddTorusPoints(5);
    PipelineItem* fit = w->AddFitFilter(cloud);
    QSignalSpy done(w, &MainWindow::filterFinished);
    w->GetProperties()->Apply();
    QVERIFY(WaitFit(w));
    QCOMPARE(done.count(), 1);
    QCOMPARE(done.at(0).at(0).toBool(), false);
    QVERIFY(!fit->HasOutput());
    const QString last = w->GetMessages()->Last(slimqt::MessagesPanel::Error);
    QVERIFY2(last.contains("failed") && last.contains("points"), qPrintable(last));
  }

  // Polygonize a tree in the worker: a closed triangle mesh on the torus, shown by VTK's
  // mapper beside (here: instead of) the SLIM surface.
  void PolygonizeTorusTree()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    QVERIFY(tree);
    QVERIFY(!w->AddPolygonizeFilter(nullptr));
    PipelineItem* poly = w->AddPolygonizeFilter(tree);
    QVERIFY(poly);
    slimqt::PolygonizeSettings settings;
    settings.CellsAcrossDiagonal = 64;
    w->GetProperties()->Edit(settings);
    double highest = 0.0;
    connect(w, &MainWindow::filterProgress, [&](double f) { highest = std::max(highest, f); });
    w->GetProperties()->Apply();
    QVERIFY(WaitFit(w));
    QVERIFY2(poly->HasOutput(), qPrintable(w->GetMessages()->Text()));
    QCOMPARE(highest, 1.0);
    QCOMPARE(poly->Poly.CellsAcrossDiagonal, 64.0);
    vtkPolyData* mesh = poly->Output;
    QVERIFY(mesh->GetNumberOfPolys() > 1000);
    double worst = 0.0;
    double sum = 0.0;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      const double d = std::abs(std::hypot(std::hypot(p[0], p[1]) - 1.0, p[2]) - 0.35);
      worst = std::max(worst, d);
      sum += d;
    }
    const double mean = sum / mesh->GetNumberOfPoints();
    qInfo("polygonized torus: %lld triangles, distance to the torus mean %.2e, largest %.2e",
      static_cast<long long>(mesh->GetNumberOfPolys()),
      mean,
      worst);
    QVERIFY(mean < 5e-3);
    QVERIFY(worst < 0.05);
    QVERIFY(!w->GetPipeline()->IsVisible(tree));
    RenderView* view = w->GetActiveView();
    QVERIFY(!view->GetRepresentation(poly)->GetSLIMMapper());
    Spin(50);
    QVERIFY(CoveredPixels(view->Grab()) > 1000);
    QVERIFY(w->GetMessages()->Text().contains("triangles"));
  }

  // Save the state, load it in a fresh window: the same image, view by view.
  void StateRoundTripSameImage()
  {
    MainWindow* w = this->NewWindow(300, 200);
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    PipelineItem* cloud = w->OpenFile(DataFile("torus.xyz"));
    PipelineItem* fit = w->AddFitFilter(cloud);
    slimqt::FitSettings settings = fit->Fit;
    settings.Tolerance = 3e-3;
    w->GetProperties()->Edit(settings);
    w->GetProperties()->Apply();
    QVERIFY(WaitFit(w));
    QVERIFY(fit->IsTree());
    slimqt::DisplaySettings d = tree->Display;
    d.ColorArray = "Level";
    d.ColorMap = "Viridis";
    w->GetPipeline()->SetDisplay(tree, d);
    w->GetPipeline()->SetVisible(fit, false);
    RenderView* view = w->GetActiveView();
    view->GetCamera()->Elevation(40);
    view->GetCamera()->Azimuth(25);
    const double bg[3] = { 0.1, 0.2, 0.15 };
    view->SetBackground(bg);
    Spin(50);
    vtkSmartPointer<vtkImageData> before = view->Grab();
    const QString state = OutputFile("state.json");
    QVERIFY(w->SaveState(state));
    const long long nodes = vtkSLIMTree::GetNumberOfNodes(fit->Output);

    // A new window, another camera, then the state.
    MainWindow* w2 = this->NewWindow(300, 200);
    QVERIFY(w2->LoadState(state));
    Spin(100);
    QCOMPARE(int(w2->GetPipeline()->Items().size()), 3);
    RenderView* view2 = w2->GetActiveView();
    view2->GetWidget()->setFixedSize(300, 200);
    Spin(100);
    vtkSmartPointer<vtkImageData> after = view2->Grab();
    WritePNG(before, OutputFile("state-before.png"));
    WritePNG(after, OutputFile("state-after.png"));
    const int diff = MaxDifference(before, after);
    QVERIFY2(diff >= 0 && diff <= 2, qPrintable(QString("largest difference %1").arg(diff)));
    PipelineItem* fit2 = w2->GetPipeline()->Items().back();
    QCOMPARE(fit2->Kind, ItemKind::FitFilter);
    QCOMPARE(fit2->Fit.Tolerance, 3e-3);
    QCOMPARE(vtkSLIMTree::GetNumberOfNodes(fit2->Output), vtkIdType(nodes));
    QVERIFY(!w2->GetPipeline()->IsVisible(fit2));
    // Damaged state files are refused with a message.
    const QString bad = OutputFile("bad-state.json");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"application\": \"slim-studio\", ");
    f.close();
    QVERIFY(!w2->LoadState(bad));
    QVERIFY(w2->GetMessages()->Last(slimqt::MessagesPanel::Error).contains("not JSON"));
  }

  // Two views side by side; linked, a drag in one moves the other.
  void SplitViewLinkedCameras()
  {
    MainWindow* w = this->NewWindow(400, 200);
    QVERIFY(w->OpenFile(DataFile("torus.vtp")));
    RenderView* left = w->GetActiveView();
    left->GetWidget()->setMinimumSize(120, 120);
    left->GetWidget()->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
    RenderView* right = w->GetViews()->Split(Qt::Horizontal);
    QCOMPARE(int(w->GetViews()->GetViews().size()), 2);
    QVERIFY(right != left);
    Spin(150);
    QVERIFY(right->GetWidget()->x() > 0 ||
      right->mapTo(w, QPoint(0, 0)).x() > left->mapTo(w, QPoint(0, 0)).x());
    QVERIFY(CoveredPixels(right->Grab()) > 500);

    // Unlinked: dragging the left view leaves the right one alone.
    double rightBefore[3];
    right->GetCamera()->GetPosition(rightBefore);
    Drag(left->GetWidget(), QPoint(60, 60), QPoint(110, 80));
    Spin(50);
    double p[3];
    right->GetCamera()->GetPosition(p);
    QVERIFY(vtkMath::Distance2BetweenPoints(p, rightBefore) < 1e-12);

    w->GetViews()->SetActiveView(left);
    w->GetViews()->SetCamerasLinked(true);
    Spin(50);
    vtkSmartPointer<vtkImageData> rightImage = right->Grab();
    double leftBefore[3];
    left->GetCamera()->GetPosition(leftBefore);
    Drag(right->GetWidget(), QPoint(60, 60), QPoint(20, 100));
    Spin(100);
    double l[3], r[3];
    left->GetCamera()->GetPosition(l);
    right->GetCamera()->GetPosition(r);
    QVERIFY2(vtkMath::Distance2BetweenPoints(l, leftBefore) > 1e-6, "the left camera moved");
    QVERIFY(vtkMath::Distance2BetweenPoints(l, r) < 1e-12);
    QVERIFY(MaxDifference(rightImage, right->Grab()) > 20);
    WritePNG(left->Grab(), OutputFile("linked-left.png"));
    WritePNG(right->Grab(), OutputFile("linked-right.png"));
    const int diff = MaxDifference(left->Grab(), right->Grab());
    if (left->GetWidget()->size() == right->GetWidget()->size())
    {
      QVERIFY2(diff >= 0 && diff <= 2, "linked views of the same size show the same image");
    }
    w->GetViews()->CloseActiveView();
    QCOMPARE(int(w->GetViews()->GetViews().size()), 1);
  }

  // Interactive LOD: while a drag moves the camera, a screen-radius cut is coarsened
  // (the mapper's adaptive threshold); the still frame after it uses the cut's own.
  void InteractiveLODWhileDragging()
  {
    const QString moai = SharedFile("data/slim/moai_0.02.slim2");
    if (moai.isEmpty())
    {
      QSKIP("the shared moai (SLIM_SHARED_DIR/data/slim/moai_0.02.slim2) is absent");
    }
    MainWindow* w = this->NewWindow(400, 400);
    PipelineItem* item = w->OpenFile(moai);
    QVERIFY(item);
    slimqt::DisplaySettings d = item->Display;
    d.CutMode = 3; // SCREEN_RADIUS
    d.PixelThreshold = 1.0;
    d.InteractiveLOD = true;
    w->GetProperties()->Edit(d);
    w->GetProperties()->Apply();
    RenderView* view = w->GetActiveView();
    // The interactor asks for 100 frames a second while moving: no frame here is that fast.
    view->GetRenderWindow()->GetInteractor()->SetDesiredUpdateRate(100.0);
    Spin(100);
    double coarsest = 0.0;
    long long fewest = -1;
    connect(view,
      &RenderView::frameRendered,
      [&](const slimqt::FrameStats& s)
      {
        coarsest = std::max(coarsest, s.PixelThreshold);
        fewest = fewest < 0 ? s.DrawnNodes : std::min(fewest, s.DrawnNodes);
      });
    Drag(view->GetWidget(), QPoint(200, 200), QPoint(260, 230), 12);
    Spin(200);
    view->Render();
    const slimqt::FrameStats still = view->GetLastStats();
    qInfo("screen-radius cut: largest threshold while dragging %.2f px (%lld nodes), still "
          "frame %.2f px (%lld nodes)",
      coarsest,
      fewest,
      still.PixelThreshold,
      still.DrawnNodes);
    QVERIFY(coarsest > 1.5);
    QVERIFY(fewest < still.DrawnNodes);
    QCOMPARE(still.PixelThreshold, 1.0);
    // Off: the drag keeps the cut's threshold.
    d.InteractiveLOD = false;
    w->GetProperties()->Edit(d);
    w->GetProperties()->Apply();
    coarsest = 0.0;
    Drag(view->GetWidget(), QPoint(200, 200), QPoint(150, 230), 6);
    Spin(100);
    QCOMPARE(coarsest, 1.0);
  }

  // A click with picking on reports the position, the node and its arrays.
  void PickReportsNode()
  {
    MainWindow* w = this->NewWindow();
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    RenderView* view = w->GetActiveView();
    view->SetAxisView(5); // looking down -Z: the ring around the hole
    Spin(50);
    // The display position of the outer equator point (1.35, 0, 0).
    vtkRenderer* ren = view->GetRenderer();
    ren->SetWorldPoint(1.2, 0.0, 0.35, 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    const int x = int(std::lround(d[0]));
    const int y = int(std::lround(d[1]));
    slimqt::PickResult pick = view->Pick(x, y);
    QVERIFY2(pick.Hit, qPrintable(pick.Text));
    QCOMPARE(pick.Item, tree);
    QVERIFY(pick.NodeId >= 0 && pick.NodeId < 780);
    // On the torus: (rho - 1)^2 + z^2 = 0.35^2, within the fit's tolerance.
    const double rho = std::hypot(pick.Position[0], pick.Position[1]);
    const double dist = std::abs(std::hypot(rho - 1.0, pick.Position[2]) - 0.35);
    QVERIFY2(dist < 0.02, qPrintable(QString("distance to the torus %1").arg(dist)));
    // The node's support sphere holds the picked point.
    double c[3];
    tree->Output->GetPoint(pick.NodeId, c);
    const double radius = tree->Output->GetPointData()
                            ->GetArray(vtkSLIMTree::RadiusArrayName())
                            ->GetTuple1(pick.NodeId);
    QVERIFY(std::sqrt(vtkMath::Distance2BetweenPoints(c, pick.Position)) <= 1.5 * radius);
    QVERIFY(pick.Text.contains(QString("node: %1").arg(pick.NodeId)));
    QVERIFY(pick.Text.contains("Radius:"));
    // The same through a click, picking on (View > Pick).
    view->SetPickingEnabled(true);
    const QPoint at(x, view->GetWidget()->height() - 1 - y);
    Click(view->GetWidget(), at);
    Spin(100);
    QVERIFY2(w->GetInfo()->PickText().contains("node:"), qPrintable(w->GetInfo()->PickText()));
    QVERIFY(!view->Pick(2, 2).Hit);
  }

  // Screenshots at sizes other than the view's, and back.
  void ScreenshotAnySize()
  {
    MainWindow* w = this->NewWindow();
    QVERIFY(w->OpenFile(DataFile("torus.vtp")));
    Spin(50);
    for (const QSize size : { QSize(640, 360), QSize(123, 321) })
    {
      const QString path =
        OutputFile(QString("screenshot-%1x%2.png").arg(size.width()).arg(size.height()));
      QVERIFY(w->SaveScreenshot(path, size.width(), size.height()));
      vtkNew<vtkPNGReader> reader;
      const QByteArray name = path.toLocal8Bit();
      reader->SetFileName(name.constData());
      reader->Update();
      int dims[3];
      reader->GetOutput()->GetDimensions(dims);
      QCOMPARE(dims[0], size.width());
      QCOMPARE(dims[1], size.height());
      QVERIFY(CoveredPixels(reader->GetOutput()) > size.width() * size.height() / 20);
    }
    vtkSmartPointer<vtkImageData> after = w->GetActiveView()->Grab();
    int dims[3];
    after->GetDimensions(dims);
    QCOMPARE(dims[0], 200);
  }

  void AboutNamesVersions()
  {
    MainWindow* w = this->NewWindow();
    QVERIFY(w->OpenFile(DataFile("torus.vtp")));
    Spin(50);
    const QString about = w->AboutText();
    QVERIFY2(about.contains(vtkVersion::GetVTKVersion()), qPrintable(about));
    QVERIFY(about.contains(qVersion()));
    QVERIFY2(about.contains("OpenGL renderer"), qPrintable(about));
  }

  // The whole window (for a look at the layout) with a tree and the panels filled.
  void WindowLayout()
  {
    this->Window = std::make_unique<MainWindow>();
    MainWindow* w = this->Window.get();
    w->resize(1100, 700);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    const QString moai = SharedFile("data/slim/moai_0.02.slim2");
    PipelineItem* item = w->OpenFile(moai.isEmpty() ? DataFile("torus.vtp") : moai);
    QVERIFY(item);
    slimqt::DisplaySettings d = item->Display;
    d.ColorArray = "Level";
    w->GetProperties()->Edit(d);
    w->GetProperties()->Apply();
    w->GetProperties()->Specular->setValue(0.5); // one pending edit, highlighted
    w->GetActiveView()->GetCamera()->Azimuth(30);
    Spin(300);
    QVERIFY(w->grab().save(OutputFile("studio-window.png")));
    QVERIFY(w->GetActiveView()->GetLastStats().DrawnNodes > 0);
    QVERIFY(w->GetInfo()->StatsText().contains("nodes drawn"));
  }
};

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SLIM-VTK");
  QApplication::setApplicationName("slim-studio-test");
  TestSlimStudio test;
  return QTest::qExec(&test, argc, argv);
}

#include "TestSlimStudio.moc"
