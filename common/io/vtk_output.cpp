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
#include <vtkXMLPolyDataWriter.h>

namespace cartwheel {

template <int Dim> void write_surface_vtp(const std::filesystem::path& path,
                                          const Surface<Dim>& surface,
                                          const std::vector<FacetField>& fields) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(surface.vertices.size()));
    for (std::size_t i = 0; i < surface.vertices.size(); ++i) {
        const auto& p = surface.vertices[i];
        points->SetPoint(static_cast<vtkIdType>(i), p[0], p[1], Dim == 3 ? p[Dim - 1] : 0.0);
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

template void write_surface_vtp(const std::filesystem::path&, const Surface<2>&,
                                const std::vector<FacetField>&);
template void write_surface_vtp(const std::filesystem::path&, const Surface<3>&,
                                const std::vector<FacetField>&);

} // namespace cartwheel
