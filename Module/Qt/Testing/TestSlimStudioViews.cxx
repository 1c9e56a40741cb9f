// SPDX-FileCopyrightText: Copyright (c) SLIM-VTK developers
// SPDX-License-Identifier: BSD-3-Clause
// SLIM Studio's per-view visibility (ParaView's): the eye column shows and toggles the
// active view's visibility, a new item shows in the active view only, a filter's output
// hides its input there, and state files keep each view's visibility (and older files,
// one visibility per item, still load). Each function is one ctest test under Xvfb
// (Module/Qt/Testing/CMakeLists.txt).
#include "SlimQtMainWindow.h"
#include "SlimQtMessages.h"
#include "SlimQtPropertiesPanel.h"
#include "SlimQtRenderView.h"
#include "SlimQtRepresentation.h"
#include "SlimQtViewLayout.h"
#include "slimStudioTestUtilities.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkRenderer.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>

using namespace slimstudiotest;
using slimqt::ItemKind;
using slimqt::MainWindow;
using slimqt::PipelineItem;
using slimqt::RenderView;

namespace
{
/** The eye column's check state of `item` (the active view's visibility). */
bool Eye(MainWindow* w, PipelineItem* item)
{
  slimqt::Pipeline* p = w->GetPipeline();
  return p->data(p->IndexOf(item), Qt::CheckStateRole).toInt() == Qt::Checked;
}

/** Pixels whose colours differ by more than 40 in some channel (-1: other sizes). */
long DifferentPixels(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return -1;
  }
  long count = 0;
  for (int y = 0; y < da[1]; ++y)
  {
    for (int x = 0; x < da[0]; ++x)
    {
      auto* pa = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
      auto* pb = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
      for (int c = 0; c < 3; ++c)
      {
        if (std::abs(int(pa[c]) - int(pb[c])) > 40)
        {
          ++count;
          break;
        }
      }
    }
  }
  return count;
}
} // namespace

class TestSlimStudioViews : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<MainWindow> Window;

  /** A shown main window split in two views of 200 x 200 pixels, the left one active. */
  MainWindow* NewSplitWindow()
  {
    this->Window = std::make_unique<MainWindow>();
    this->Window->resize(1100, 760);
    this->Window->show();
    if (!QTest::qWaitForWindowExposed(this->Window.get()))
    {
      qWarning("the main window was not exposed");
    }
    this->Window->GetViews()->Split(Qt::Horizontal);
    for (RenderView* view : this->Window->GetViews()->GetViews())
    {
      view->GetWidget()->setFixedSize(200, 200);
    }
    Spin(150);
    return this->Window.get();
  }

  /** Both views show the same camera. */
  static bool SameCamera(RenderView* a, RenderView* b)
  {
    double pa[3], pb[3], fa[3], fb[3];
    a->GetCamera()->GetPosition(pa);
    b->GetCamera()->GetPosition(pb);
    a->GetCamera()->GetFocalPoint(fa);
    b->GetCamera()->GetFocalPoint(fb);
    return vtkMath::Distance2BetweenPoints(pa, pb) < 1e-12 &&
      vtkMath::Distance2BetweenPoints(fa, fb) < 1e-12;
  }

private slots:
  void init() { slimqt::OutputWindow::Install(nullptr); }
  void cleanup()
  {
    this->Window.reset();
    Spin(20);
  }

  // The tree in view 1, its polygonization in view 2, linked cameras; saved and loaded.
  void PerViewVisibility()
  {
    MainWindow* w = this->NewSplitWindow();
    slimqt::Pipeline* pipeline = w->GetPipeline();
    slimqt::ViewLayout* layout = w->GetViews();
    QCOMPARE(int(layout->GetViews().size()), 2);
    RenderView* v1 = layout->GetViews()[0];
    RenderView* v2 = layout->GetViews()[1];
    QCOMPARE(layout->GetActiveView(), v2); // the new view of a split
    Click(v1->GetWidget(), QPoint(10, 10));
    QCOMPARE(layout->GetActiveView(), v1);
    QCOMPARE(w->GetActiveView(), v1);
    // The active view has a frame (the window's highlight colour), the other none.
    QVERIFY(v1->autoFillBackground());
    QVERIFY(!v2->autoFillBackground());
    QVERIFY(w->grab().save(OutputFile("per-view-window.png")));

    // A new item shows in the active view only.
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    QVERIFY(tree);
    QVERIFY(v1->IsItemVisible(tree));
    QVERIFY(!v2->IsItemVisible(tree));
    QVERIFY(Eye(w, tree));

    // Another active view: the eye column follows it; toggling it changes that view only.
    QSignalSpy eyes(pipeline, &QAbstractItemModel::dataChanged);
    Click(v2->GetWidget(), QPoint(10, 10));
    QCOMPARE(layout->GetActiveView(), v2);
    QVERIFY(eyes.count() >= 1);
    QVERIFY(!Eye(w, tree));
    QVERIFY(pipeline->setData(pipeline->IndexOf(tree), Qt::Checked, Qt::CheckStateRole));
    QVERIFY(Eye(w, tree));
    QVERIFY(v1->IsItemVisible(tree));
    QVERIFY(v2->IsItemVisible(tree));

    // Polygonize in view 2: the mesh shows there and hides its input there only.
    PipelineItem* poly = w->AddPolygonizeFilter(tree);
    QVERIFY(poly);
    QVERIFY(!v1->IsItemVisible(poly));
    QVERIFY(v2->IsItemVisible(poly));
    slimqt::PolygonizeSettings settings;
    settings.CellsAcrossDiagonal = 48;
    w->GetProperties()->Edit(settings);
    w->GetProperties()->Apply();
    w->WaitForFilter();
    Spin(50);
    QVERIFY2(poly->HasOutput(), qPrintable(w->GetMessages()->Text()));
    QVERIFY(!Eye(w, tree));
    QVERIFY(Eye(w, poly));
    slimqt::DisplaySettings d = poly->Display;
    d.Color[0] = 1.0;
    d.Color[1] = 0.45;
    d.Color[2] = 0.1; // orange, so the two views differ where both cover the torus
    pipeline->SetDisplay(poly, d);

    // Each view's visible props: the tree (vtkSLIMMapper) in 1, the mesh in 2.
    QCOMPARE(v1->GetVisibleItems(), std::vector<PipelineItem*>{ tree });
    QCOMPARE(v2->GetVisibleItems(), std::vector<PipelineItem*>{ poly });
    QCOMPARE(v1->GetRenderer()->VisibleActorCount(), 1);
    QCOMPARE(v2->GetRenderer()->VisibleActorCount(), 1);
    QVERIFY(v1->GetRepresentation(tree)->GetSLIMMapper());
    QVERIFY(v1->GetRepresentation(tree)->GetActor()->GetVisibility());
    QVERIFY(!v1->GetRepresentation(poly)->GetActor()->GetVisibility());
    QVERIFY(!v2->GetRepresentation(poly)->GetSLIMMapper());
    QVERIFY(v2->GetRepresentation(poly)->GetActor()->GetVisibility());
    QVERIFY(!v2->GetRepresentation(tree)->GetActor()->GetVisibility());

    // Linked cameras: one camera, a drag in view 1 turns view 2; the images differ.
    layout->SetCamerasLinked(true);
    v1->ResetCamera();
    Drag(v1->GetWidget(), QPoint(60, 100), QPoint(100, 70));
    Spin(150);
    QVERIFY(SameCamera(v1, v2));
    vtkSmartPointer<vtkImageData> g1 = v1->Grab();
    vtkSmartPointer<vtkImageData> g2 = v2->Grab();
    WritePNG(g1, OutputFile("per-view-1.png"));
    WritePNG(g2, OutputFile("per-view-2.png"));
    QVERIFY(CoveredPixels(g1) > 2000);
    QVERIFY(CoveredPixels(g2) > 2000);
    const long different = DifferentPixels(g1, g2);
    qInfo("covered pixels: view 1 %ld, view 2 %ld; %ld pixels differ by more than 40",
      CoveredPixels(g1),
      CoveredPixels(g2),
      different);
    QVERIFY2(different > 1000, "the tree and the orange mesh give different images");

    // Saved and loaded in a fresh window: each view's visibility and image again.
    const QString state = OutputFile("per-view-state.json");
    QVERIFY(w->SaveState(state));
    MainWindow* w2 = this->NewSplitWindow(); // (w is gone)
    QVERIFY(w2->LoadState(state));
    Spin(100);
    const auto& views = w2->GetViews()->GetViews();
    QCOMPARE(int(views.size()), 2);
    for (RenderView* view : views)
    {
      view->GetWidget()->setFixedSize(200, 200);
    }
    Spin(150);
    const auto items = w2->GetPipeline()->Items();
    QCOMPARE(int(items.size()), 2);
    PipelineItem* tree2 = items[0];
    PipelineItem* poly2 = items[1];
    QCOMPARE(poly2->Kind, ItemKind::Polygonize);
    QCOMPARE(views[0]->GetVisibleItems(), std::vector<PipelineItem*>{ tree2 });
    QCOMPARE(views[1]->GetVisibleItems(), std::vector<PipelineItem*>{ poly2 });
    QCOMPARE(w2->GetViews()->GetActiveView(), views[0]); // the drag made view 1 active
    QVERIFY(Eye(w2, tree2));
    QVERIFY(!Eye(w2, poly2));
    QVERIFY(w2->GetViews()->GetCamerasLinked());
    QVERIFY(SameCamera(views[0], views[1]));
    const int d1 = MaxDifference(g1, views[0]->Grab());
    const int d2 = MaxDifference(g2, views[1]->Grab());
    WritePNG(views[0]->Grab(), OutputFile("per-view-loaded-1.png"));
    WritePNG(views[1]->Grab(), OutputFile("per-view-loaded-2.png"));
    QVERIFY2(d1 >= 0 && d1 <= 2 && d2 >= 0 && d2 <= 2,
      qPrintable(QString("largest differences after loading %1, %2").arg(d1).arg(d2)));
    Click(views[1]->GetWidget(), QPoint(10, 10));
    QCOMPARE(w2->GetViews()->GetActiveView(), views[1]);
    QVERIFY(Eye(w2, poly2));
    QVERIFY(!Eye(w2, tree2));
  }

  // A state file of the older kind (one visibility per item) shows it in every view.
  void OlderStateOneVisibilityPerItem()
  {
    MainWindow* w = this->NewSplitWindow();
    PipelineItem* tree = w->OpenFile(DataFile("torus.vtp"));
    QVERIFY(tree);
    PipelineItem* cloud = w->OpenFile(DataFile("torus.xyz"));
    QVERIFY(cloud);
    const QString saved = OutputFile("older-state-new.json");
    QVERIFY(w->SaveState(saved));
    QFile in(saved);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
    in.close();
    QJsonArray items = root["pipeline"].toArray();
    QCOMPARE(items.size(), 2);
    for (int i = 0; i < items.size(); ++i)
    {
      QJsonObject o = items[i].toObject();
      QVERIFY(o.contains("visibleInViews"));
      o.remove("visibleInViews");
      o["visible"] = i == 0; // the tree shown, the cloud hidden
      items[i] = o;
    }
    root["pipeline"] = items;
    const QString older = OutputFile("older-state.json");
    QFile out(older);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(root).toJson());
    out.close();

    QVERIFY(w->LoadState(older));
    Spin(100);
    const auto all = w->GetPipeline()->Items();
    QCOMPARE(int(all.size()), 2);
    QCOMPARE(int(w->GetViews()->GetViews().size()), 2);
    for (RenderView* view : w->GetViews()->GetViews())
    {
      QCOMPARE(view->GetVisibleItems(), std::vector<PipelineItem*>{ all[0] });
    }
    QVERIFY(Eye(w, all[0]));
    QVERIFY(!Eye(w, all[1]));
  }
};

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SLIM-VTK");
  QApplication::setApplicationName("slim-studio-test");
  TestSlimStudioViews test;
  return QTest::qExec(&test, argc, argv);
}

#include "TestSlimStudioViews.moc"
