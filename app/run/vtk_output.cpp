#include "app/run/vtk_output.h"

#include <ostream>

#include "engine/format.h"

namespace rockfrac::app {

namespace {

template <class T>
void data_array(std::ostream& out, const char* type, const std::string& name,
                const std::vector<T>& values) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if constexpr (std::is_floating_point_v<T>)
      out << format_c_shortest(values[i]);
    else
      out << values[i];
    out << ((i + 1) % 8 == 0 || i + 1 == values.size() ? "\n" : " ");
  }
  out << "        </DataArray>\n";
}

}  // namespace

void write_vtu(std::ostream& out, const Model& m, const State& s) {
  const std::size_t n = s.size();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n"
      << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
         "format=\"ascii\">"
      << format_c_shortest(s.time) << "</DataArray>\n"
      << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    out << format_c_shortest(s.x[i]) << " " << format_c_shortest(s.y[i]) << " 0\n";
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  data_array(out, "Int64", "connectivity", connectivity);
  data_array(out, "Int64", "offsets", offsets);
  data_array(out, "UInt8", "types", std::vector<int>(n, 1));  // VTK_VERTEX
  out << "      </Cells>\n      <PointData Scalars=\"damage\">\n";
  for (const StateFieldInfo& f : state_fields()) data_array(out, "Float64", f.name, s.*f.member);
  data_array(out, "Int32", "mineral", m.mineral);
  data_array(out, "Int32", "grain", m.grain);
  data_array(out, "Int32", "specimen_index", m.specimen_index);
  out << "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

std::string pvd_index(const std::vector<VtkEntry>& files) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  for (const VtkEntry& e : files)
    text += "    <DataSet timestep=\"" + format_c_shortest(e.time) + "\" part=\"0\" file=\"" + e.file +
            "\"/>\n";
  return text + "  </Collection>\n</VTKFile>\n";
}

}  // namespace rockfrac::app
