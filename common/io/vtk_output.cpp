#include "common/io/vtk_output.hpp"

#include "common/core/error.hpp"
#include "common/io/atomic_output.hpp"

#include <fmt/format.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <unordered_map>

namespace cartwheel {

template <int Dim>
void write_surface_vtp(const std::filesystem::path& path, const Surface<Dim>& surface,
                       const std::vector<FacetField>& fields, const PointPlacement* placement) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(surface.vertices.size()));
    for (std::size_t i = 0; i < surface.vertices.size(); ++i) {
        const auto& v = surface.vertices[i];
        std::array<double, 3> p{v[0], v[1], Dim == 3 ? v[Dim - 1] : 0.0};
        if (placement) p = placement->apply(p);
        points->SetPoint(static_cast<vtkIdType>(i), p[0], p[1], p[2]);
    }
    vtkNew<vtkCellArray> cells;
    for (const auto& f : surface.facets) {
        vtkIdType ids[Dim];
        for (int k = 0; k < Dim; ++k) ids[k] = f[k];
        cells->InsertNextCell(Dim, ids);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    if constexpr (Dim == 3)
        poly->SetPolys(cells);
    else
        poly->SetLines(cells);

    vtkNew<vtkIntArray> component;
    component->SetName("component");
    vtkNew<vtkIntArray> tag;
    tag->SetName("component_tag");
    for (std::int32_t c : surface.facet_component) {
        component->InsertNextValue(c);
        tag->InsertNextValue(surface.components[static_cast<std::size_t>(c)].tag);
    }
    poly->GetCellData()->AddArray(component);
    poly->GetCellData()->AddArray(tag);
    for (const FacetField& field : fields) {
        if (field.values.size() !=
            surface.facets.size() * static_cast<std::size_t>(field.components))
            throw std::invalid_argument("facet field " + field.name + " has the wrong size");
        vtkNew<vtkDoubleArray> array;
        array->SetName(field.name.c_str());
        array->SetNumberOfComponents(field.components);
        array->SetNumberOfTuples(static_cast<vtkIdType>(surface.facets.size()));
        for (std::size_t i = 0; i < field.values.size(); ++i)
            array->SetValue(static_cast<vtkIdType>(i), field.values[i]);
        poly->GetCellData()->AddArray(array);
    }
    vtkNew<vtkStringArray> names;
    names->SetName("component_names");
    for (const Component& c : surface.components) names->InsertNextValue(c.name);
    poly->GetFieldData()->AddArray(names);

    write_atomically(path, [&](const std::filesystem::path& tmp) {
        vtkNew<vtkXMLPolyDataWriter> writer;
        writer->SetFileName(tmp.c_str());
        writer->SetInputData(poly);
        writer->SetDataModeToAppended();
        writer->SetCompressorTypeToZLib();
        if (writer->Write() != 1)
            throw InputError(fmt::format("{}: VTK could not write the file", path.string()));
    });
}

template <int Dim> void write_box_cells_vtu(const std::filesystem::path& path,
                                            const std::vector<std::array<double, Dim>>& lo,
                                            const std::vector<std::array<double, Dim>>& hi,
                                            std::vector<CellField>& fields,
                                            const PointPlacement* placement) {
    if (lo.size() != hi.size()) throw std::invalid_argument("write_box_cells_vtu: lo/hi sizes");
    using Point = std::array<double, 3>;
    struct PointHash {
        std::size_t operator()(const Point& p) const {
            std::size_t h = 0;
            for (double x : p) h = h * 1000003u ^ std::hash<double>{}(x);
            return h;
        }
    };
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkUnstructuredGrid> grid;
    { // the corner index is freed before the arrays are attached and written
        std::unordered_map<Point, vtkIdType, PointHash> index;
        index.reserve(lo.size() * 2);
        auto point_id = [&](const Point& p) {
            auto [it, fresh] = index.emplace(p, static_cast<vtkIdType>(index.size()));
            if (fresh) {
                const Point q = placement ? placement->apply(p) : p;
                points->InsertNextPoint(q[0], q[1], q[2]);
            }
            return it->second;
        };
        grid->Allocate(static_cast<vtkIdType>(lo.size()));
        constexpr int corners = 1 << Dim;
        for (std::size_t c = 0; c < lo.size(); ++c) {
            vtkIdType ids[corners];
            // VTK's voxel/pixel corner order is the bit order x, y, z (x fastest).
            for (int k = 0; k < corners; ++k) {
                Point p{0.0, 0.0, 0.0};
                for (int a = 0; a < Dim; ++a)
                    p[static_cast<std::size_t>(a)] = (k >> a) & 1
                                                         ? hi[c][static_cast<std::size_t>(a)]
                                                         : lo[c][static_cast<std::size_t>(a)];
                ids[k] = point_id(p);
            }
            if (!placement) {
                grid->InsertNextCell(Dim == 3 ? VTK_VOXEL : VTK_PIXEL, corners, ids);
                continue;
            }
            // Hexahedron and quad corners run round each face: bit orders 0 1 3 2 (4 5 7 6).
            constexpr int round[8] = {0, 1, 3, 2, 4, 5, 7, 6};
            vtkIdType placed[corners];
            for (int k = 0; k < corners; ++k) placed[k] = ids[round[k]];
            grid->InsertNextCell(Dim == 3 ? VTK_HEXAHEDRON : VTK_QUAD, corners, placed);
        }
    }
    grid->SetPoints(points);
    for (CellField& field : fields) {
        if (field.components < 1 ||
            field.values.size() != lo.size() * static_cast<std::size_t>(field.components))
            throw std::invalid_argument("cell field " + field.name + " has the wrong size");
        vtkNew<vtkDoubleArray> array;
        array->SetName(field.name.c_str());
        array->SetNumberOfComponents(field.components);
        // save = 1: VTK reads the caller's values in place and never frees them.
        array->SetArray(field.values.data(), static_cast<vtkIdType>(field.values.size()), 1);
        grid->GetCellData()->AddArray(array);
    }
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        vtkNew<vtkXMLUnstructuredGridWriter> writer;
        writer->SetFileName(tmp.c_str());
        writer->SetInputData(grid);
        writer->SetDataModeToAppended();
        writer->SetCompressorTypeToZLib();
        if (writer->Write() != 1)
            throw InputError(fmt::format("{}: VTK could not write the file", path.string()));
    });
}

template void write_box_cells_vtu<2>(const std::filesystem::path&,
                                     const std::vector<std::array<double, 2>>&,
                                     const std::vector<std::array<double, 2>>&,
                                     std::vector<CellField>&, const PointPlacement*);
template void write_box_cells_vtu<3>(const std::filesystem::path&,
                                     const std::vector<std::array<double, 3>>&,
                                     const std::vector<std::array<double, 3>>&,
                                     std::vector<CellField>&, const PointPlacement*);
template void write_surface_vtp(const std::filesystem::path&, const Surface<2>&,
                                const std::vector<FacetField>&, const PointPlacement*);
template void write_surface_vtp(const std::filesystem::path&, const Surface<3>&,
                                const std::vector<FacetField>&, const PointPlacement*);

} // namespace cartwheel
