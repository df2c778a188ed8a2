#include "common/io/vtk_output.hpp"

#include "tests/support/fpe.hpp"
#include "tests/support/test_paths.hpp"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

using namespace cartwheel;

TEST(VtkOutput, SurfaceReadsBackInVtk) {
    test::FpeTrapsOff traps; // VTK's reader computes bounds with infinities on purpose
    Triangulation t;
    t.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    t.facets = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    t.facet_component = {0, 0, 1, 1};
    t.components = {{1, "a"}, {5, "b"}};
    auto path = test::scratch_dir("vtk_surface") / "tet.vtp";
    write_surface_vtp(path, t, {{"area", 1, {0.5, 0.5, 0.5, 0.866}}});

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    EXPECT_EQ(poly->GetNumberOfPoints(), 4);
    EXPECT_EQ(poly->GetNumberOfCells(), 4);
    auto* tags = poly->GetCellData()->GetArray("component_tag");
    ASSERT_NE(tags, nullptr);
    EXPECT_EQ(tags->GetTuple1(3), 5.0);
    ASSERT_NE(poly->GetCellData()->GetArray("area"), nullptr);
}

#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

TEST(VtkOutput, BoxCellsShareCornersAndReadBack) {
    test::FpeTrapsOff traps;
    // A level-0 cell beside two level-1 cells (2D): 3 pixels, 8 distinct corners.
    const std::vector<std::array<double, 2>> lo = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.5}};
    const std::vector<std::array<double, 2>> hi = {{1.0, 1.0}, {1.5, 0.5}, {1.5, 1.0}};
    const auto path = test::scratch_dir("vtk_cells") / "cells.vtu";
    std::vector<CellField> fields = {{"level", {0.0, 1.0, 1.0}}};
    write_box_cells_vtu<2>(path, lo, hi, fields);
    EXPECT_EQ(fields[0].values, (std::vector<double>{0.0, 1.0, 1.0})) << "lent, not changed";
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    EXPECT_EQ(grid->GetNumberOfCells(), 3);
    EXPECT_EQ(grid->GetNumberOfPoints(), 8);
    ASSERT_NE(grid->GetCellData()->GetArray("level"), nullptr);
    EXPECT_EQ(grid->GetCellData()->GetArray("level")->GetTuple1(2), 1.0);
    EXPECT_EQ(grid->GetCellType(0), VTK_PIXEL);
}
