#include "io/particleFile.H"

#include "io/dictionary.H"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPPolyDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

namespace mps
{

namespace
{

template <class ArrayType, class T>
void addScalarArray(vtkPointData* pd, const char* name, const std::vector<T>& values)
{
    vtkNew<ArrayType> a;
    a->SetName(name);
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        a->SetValue(static_cast<vtkIdType>(i), static_cast<typename ArrayType::ValueType>(values[i]));
    }
    pd->AddArray(a);
}

void addVectorArray(vtkPointData* pd, const char* name, const std::vector<vector>& values)
{
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        double v[3] = {0, 0, 0};
        for (int d = 0; d < nDim; ++d) v[d] = values[i][d];
        a->SetTuple(static_cast<vtkIdType>(i), v);
    }
    pd->AddArray(a);
}

void addFieldScalars(vtkFieldData* fd, const char* name, const std::vector<double>& values)
{
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t k = 0; k < values.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), values[k]);
    fd->AddArray(a);
}

vtkDataArray* requireArray(vtkPointData* pd, const char* name, int components, const std::filesystem::path& file)
{
    vtkDataArray* a = pd->GetArray(name);
    if (!a || a->GetNumberOfComponents() != components)
    {
        throw inputError(file.string() + ": particle file has no point-data array '" + name + "' with "
                         + std::to_string(components) + " component(s)");
    }
    return a;
}

std::vector<double> fieldValues(vtkFieldData* fd, const char* name, int count, const std::filesystem::path& file)
{
    vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
    if (!a || a->GetNumberOfTuples() * a->GetNumberOfComponents() < count)
    {
        throw inputError(file.string() + ": particle file has no field-data array '" + name + "'");
    }
    std::vector<double> v(count);
    for (int k = 0; k < count; ++k)
        v[k] = a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
    return v;
}

//- The arrays of the particle members
const std::set<std::string>& coreArrays()
{
    static const std::set<std::string> names{"id",       "type",          "region",     "velocity",
                                             "pressure", "numberDensity", "freeSurface"};
    return names;
}

//- Writes the fields of a registry as point-data arrays, of the VTK type of their value type
struct fieldWriter : fieldVisitor
{
    vtkPointData* pd;
    std::function<bool(const std::string&)> chosen;

    fieldWriter(vtkPointData* pointData, std::function<bool(const std::string&)> isChosen)
        : pd(pointData), chosen(std::move(isChosen))
    {
    }
    bool writes(const std::string& name, const fieldOptions& o) const
    {
        return o.restart || (o.written && chosen(name));
    }
    void visit(const std::string& name, const fieldOptions& o, const std::vector<std::uint8_t>& v) override
    {
        if (writes(name, o)) addScalarArray<vtkUnsignedCharArray>(pd, name.c_str(), v);
    }
    void visit(const std::string& name, const fieldOptions& o, const std::vector<std::int32_t>& v) override
    {
        if (writes(name, o)) addScalarArray<vtkTypeInt32Array>(pd, name.c_str(), v);
    }
    void visit(const std::string& name, const fieldOptions& o, const std::vector<std::int64_t>& v) override
    {
        if (writes(name, o)) addScalarArray<vtkTypeInt64Array>(pd, name.c_str(), v);
    }
    void visit(const std::string& name, const fieldOptions& o, const std::vector<scalar>& v) override
    {
        if (writes(name, o)) addScalarArray<vtkDoubleArray>(pd, name.c_str(), v);
    }
    void visit(const std::string& name, const fieldOptions& o, const std::vector<vector>& v) override
    {
        if (writes(name, o)) addVectorArray(pd, name.c_str(), v);
    }
};

//- A point-data array into the registry, its value type from the array's type
void readField(fieldRegistry& fields, vtkDataArray& a, const std::string& name, const std::filesystem::path& file)
{
    const vtkIdType n = a.GetNumberOfTuples();
    const int components = a.GetNumberOfComponents();
    const fieldOptions options{};
    auto copy = [&](auto& values)
    {
        for (vtkIdType i = 0; i < n; ++i) values[i] = static_cast<std::decay_t<decltype(values[0])>>(a.GetTuple1(i));
    };
    if (components == 1 && vtkUnsignedCharArray::SafeDownCast(&a))
        copy(fields.addFromFile<std::uint8_t>(name, std::size_t(n), options));
    else if (components == 1 && vtkTypeInt32Array::SafeDownCast(&a))
        copy(fields.addFromFile<std::int32_t>(name, std::size_t(n), options));
    else if (components == 1 && vtkTypeInt64Array::SafeDownCast(&a))
        copy(fields.addFromFile<std::int64_t>(name, std::size_t(n), options));
    else if (components == 1)
        copy(fields.addFromFile<scalar>(name, std::size_t(n), options));
    else if (components == 3)
    {
        auto& values = fields.addFromFile<vector>(name, std::size_t(n), options);
        for (vtkIdType i = 0; i < n; ++i)
            for (int d = 0; d < nDim; ++d) values[i][d] = a.GetComponent(i, d);
    }
    else
        throw inputError(file.string() + ": point-data array '" + name + "' has " + std::to_string(components)
                         + " components (a particle field has 1 or 3)");
}

} // namespace

const std::vector<std::string>& restartFields()
{
    static const std::vector<std::string> names{"id", "type", "region", "velocity", "pressure"};
    return names;
}

namespace
{

//- The first `count` particles of p as VTK PolyData, with the chosen optional fields
vtkSmartPointer<vtkPolyData> toPolyData(const particles& p, std::size_t count, const particleFileInfo& info,
                                        const std::vector<std::string>* optional)
{
    const vtkIdType n = static_cast<vtkIdType>(count);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(n);
    vtkNew<vtkCellArray> vertices;
    vertices->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
        double x[3] = {0, 0, 0};
        double u[3] = {0, 0, 0};
        for (int d = 0; d < nDim; ++d)
        {
            x[d] = p.position[i][d];
            u[d] = p.velocity[i][d];
        }
        points->SetPoint(i, x);
        velocity->SetTuple(i, u);
        vertices->InsertNextCell(1, &i);
    }

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(vertices);
    vtkPointData* pd = poly->GetPointData();
    addScalarArray<vtkTypeInt64Array>(pd, "id", p.id);
    addScalarArray<vtkUnsignedCharArray>(pd, "type", p.type);
    addScalarArray<vtkTypeInt32Array>(pd, "region", p.region);
    pd->AddArray(velocity);
    addScalarArray<vtkDoubleArray>(pd, "pressure", p.pressure);
    // Optional fields, written when chosen: the number density and free-surface flags of the step,
    // and the fields the models added (restart fields always).
    auto chosen = [&](const std::string& name)
    { return !optional || std::find(optional->begin(), optional->end(), name) != optional->end(); };
    if (chosen("numberDensity")) addScalarArray<vtkDoubleArray>(pd, "numberDensity", p.numberDensity);
    if (chosen("freeSurface")) addScalarArray<vtkUnsignedCharArray>(pd, "freeSurface", p.freeSurface);
    fieldWriter fieldArrays{pd, chosen};
    p.fields.visit(fieldArrays);

    vtkFieldData* fd = poly->GetFieldData();
    addFieldScalars(fd, "TimeValue", {info.time});
    addFieldScalars(fd, "particleSpacing", {info.particleSpacing});
    addFieldScalars(fd, "domainMin", std::vector<double>(info.domainMin.data(), info.domainMin.data() + nDim));
    addFieldScalars(fd, "domainMax", std::vector<double>(info.domainMax.data(), info.domainMax.data() + nDim));
    vtkNew<vtkStringArray> names;
    names->SetName("regionNames");
    for (const auto& name : p.regionNames) names->InsertNextValue(name);
    fd->AddArray(names);

    return poly;
}

//- The summary (.pvtp) of pieces every rank has written already: VTK's parallel writer, on one
//  rank, with its pieces' own writing left out; each piece is listed (its file is there, empty or
//  not), and the arrays are those of the writer's input. (With VTK's MPI controller every rank
//  would write its piece inside the writer, and a rank whose piece failed there would leave the
//  others waiting in the writer's reduce.)
class summaryWriter : public vtkXMLPPolyDataWriter
{
public:
    static summaryWriter* New();
    vtkTypeMacro(summaryWriter, vtkXMLPPolyDataWriter);

protected:
    int WritePieceInternal() override
    {
        PieceWrittenFlags[GetCurrentPiece()] = 1;
        return 1;
    }
};
vtkStandardNewMacro(summaryWriter);

//- VTK's reader of a .pvtp, which also tells how many particles each piece held
class summaryReader : public vtkXMLPPolyDataReader
{
public:
    static summaryReader* New();
    vtkTypeMacro(summaryReader, vtkXMLPPolyDataReader);
    std::vector<std::size_t> pieceSizes()
    {
        std::vector<std::size_t> sizes;
        for (int k = 0; k < GetNumberOfPieces(); ++k) sizes.push_back(std::size_t(GetNumberOfPointsInPiece(k)));
        return sizes;
    }
};
vtkStandardNewMacro(summaryReader);

//- Appended binary, zlib, 64-bit headers: the settings of every particle file

template <class Writer> void configure(Writer& writer)
{
    writer.SetDataModeToAppended();
    writer.EncodeAppendedDataOff();
    writer.SetCompressorTypeToZLib();
    writer.SetHeaderTypeToUInt64();
}

} // namespace

void writeParticleFile(const std::filesystem::path& file, const particles& p, const particleFileInfo& info,
                       const std::vector<std::string>* optional)
{
    const auto poly = toPolyData(p, p.size(), info, optional);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(poly);
    configure(*writer);
    if (writer->Write() != 1)
    {
        throw std::runtime_error("cannot write particle file " + file.string());
    }
}

std::filesystem::path particlePieceFile(const std::filesystem::path& summary, int piece)
{
    return summary.parent_path() / (summary.stem().string() + "_" + std::to_string(piece) + ".vtp");
}

void writeParticlePiece(const std::filesystem::path& summary, const particles& p, std::size_t count,
                        const particleFileInfo& info, int piece, const std::vector<std::string>* optional)
{
    const std::filesystem::path file = particlePieceFile(summary, piece);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(toPolyData(p, count, info, optional));
    configure(*writer);
    if (writer->Write() != 1) throw std::runtime_error("cannot write particle file " + file.string());
}

void writeParticleSummary(const std::filesystem::path& summary, const particles& p, const particleFileInfo& info,
                          int pieces, const std::vector<std::string>* optional)
{
    vtkNew<summaryWriter> writer;
    writer->SetFileName(summary.c_str());
    // The summary lists the arrays, not their values: none of the particles is converted
    writer->SetInputData(toPolyData(p, 0, info, optional));
    writer->SetController(nullptr);
    writer->SetNumberOfPieces(pieces);
    writer->SetStartPiece(0);
    writer->SetEndPiece(pieces - 1);
    writer->SetWriteSummaryFile(1);
    configure(*writer);
    if (writer->Write() != 1) throw std::runtime_error("cannot write particle file " + summary.string());
}

particles readParticleFile(const std::filesystem::path& file, particleFileInfo& info,
                           std::vector<std::size_t>* pieceSizes)
{
    if (!std::filesystem::exists(file))
    {
        throw inputError(file.string() + ": particle file not found (run mpsParticleGen first?)");
    }
    // A file written by several ranks (.pvtp) is read whole: its pieces, one after the other
    vtkSmartPointer<vtkXMLReader> reader;
    vtkSmartPointer<summaryReader> summary;
    if (file.extension() == ".pvtp")
        reader = summary = vtkSmartPointer<summaryReader>::New();
    else
        reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    if (pieceSizes) *pieceSizes = summary ? summary->pieceSizes() : std::vector<std::size_t>{};
    vtkPolyData* poly = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (reader->GetErrorCode() != 0 || !poly || !poly->GetPoints())
    {
        throw inputError(file.string() + ": not a readable VTK XML PolyData particle file");
    }
    const vtkIdType n = poly->GetNumberOfPoints();
    vtkPointData* pd = poly->GetPointData();
    vtkDataArray* id = requireArray(pd, "id", 1, file);
    vtkDataArray* type = requireArray(pd, "type", 1, file);
    vtkDataArray* velocity = requireArray(pd, "velocity", 3, file);
    vtkDataArray* pressure = requireArray(pd, "pressure", 1, file);
    vtkDataArray* region = pd->GetArray("region");
    vtkDataArray* numberDensity = pd->GetArray("numberDensity");
    vtkDataArray* freeSurface = pd->GetArray("freeSurface");

    particles p;
    p.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
        const double* x = poly->GetPoint(i);
        const double* u = velocity->GetTuple3(i);
        for (int d = 0; d < nDim; ++d)
        {
            p.position[i][d] = x[d];
            p.velocity[i][d] = u[d];
        }
        p.id[i] = static_cast<std::int64_t>(id->GetTuple1(i));
        if (!p.position[i].allFinite() || !p.velocity[i].allFinite() || !std::isfinite(pressure->GetTuple1(i)))
        {
            std::ostringstream s;
            s << file.string() << ": particle " << p.id[i] << " (point " << i
              << " of the file) has a non-finite state: "
              << "position (" << x[0] << " " << x[1] << "), velocity (" << u[0] << " " << u[1] << "), pressure "
              << pressure->GetTuple1(i) << " (a particle file from a run that blew up? start from an earlier time)";
            throw inputError(s.str());
        }
        const int t = static_cast<int>(type->GetTuple1(i));
        if (t < 0 || t > 2)
        {
            throw inputError(file.string() + ": particle " + std::to_string(p.id[i]) + " has unknown type "
                             + std::to_string(t) + " (expected 0 fluid, 1 wall, 2 dummy)");
        }
        p.type[i] = static_cast<particleType>(t);
        p.pressure[i] = pressure->GetTuple1(i);
        p.region[i] = region ? static_cast<std::int32_t>(region->GetTuple1(i)) : 0;
        p.numberDensity[i] = numberDensity ? numberDensity->GetTuple1(i) : 0.0;
        p.freeSurface[i] = freeSurface ? static_cast<std::uint8_t>(freeSurface->GetTuple1(i)) : 0;
    }

    // Every other array: a field a model added, kept for the model that adds it again (a restart
    // field keeps its values) and for post-processing.
    for (int k = 0; k < pd->GetNumberOfArrays(); ++k)
    {
        vtkDataArray* a = pd->GetArray(k);
        const std::string name = a && a->GetName() ? a->GetName() : "";
        if (name.empty() || coreArrays().count(name)) continue;
        readField(p.fields, *a, name, file);
    }

    vtkFieldData* fd = poly->GetFieldData();
    info.particleSpacing = fieldValues(fd, "particleSpacing", 1, file)[0];
    const auto lo = fieldValues(fd, "domainMin", nDim, file);
    const auto hi = fieldValues(fd, "domainMax", nDim, file);
    for (int d = 0; d < nDim; ++d)
    {
        info.domainMin[d] = lo[d];
        info.domainMax[d] = hi[d];
    }
    info.time = fd && fd->GetAbstractArray("TimeValue") ? fieldValues(fd, "TimeValue", 1, file)[0] : 0.0;
    if (auto* names = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("regionNames")) : nullptr)
    {
        for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k) p.regionNames.push_back(names->GetValue(k));
    }
    return p;
}

} // namespace mps
