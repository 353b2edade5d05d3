// SPDX-License-Identifier: GPL-3.0-or-later
// vtkOMTAreaPreserving's controls through the VTK pipeline: hole scales and
// point or cell importance arrays change the target measure as documented.
#include "MeshFileIO.h"
#include "SyntheticMeshes.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOMTAreaPreserving.h"
#include "vtkPointData.h"
#include "vtkRicciFlowCircleDomain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace
{
namespace syn = omtparam::synthetic;

/// A curved circle domain: the planar 3-hole domain lifted onto a paraboloid,
/// so the conformal map has real area distortion to remove.
vtkSmartPointer<vtkPolyData> CurvedDomain()
{
  omtparam::TriangleMesh mesh =
    syn::MakeCircleDomain({ { 0.45, 0.1, 0.15 }, { -0.4, 0.25, 0.18 }, { 0.0, -0.5, 0.16 } }, 0.04);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
  {
    mesh.V(i, 2) = 0.8 * (mesh.V(i, 0) * mesh.V(i, 0) + mesh.V(i, 1) * mesh.V(i, 1));
  }
  return omtparam_io::ToPolyData(mesh);
}

/// 2-D area of the faces flagged in `inRegion`, as a share of the map's total.
double MapAreaShare(vtkPolyData* output, const std::vector<bool>& inRegion)
{
  vtkDataArray* uv = output->GetPointData()->GetTCoords();
  double region = 0.0, total = 0.0;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    output->GetCellPoints(c, n, ids);
    const double* a = uv->GetTuple2(ids[0]);
    const double ax = a[0], ay = a[1];
    const double* b = uv->GetTuple2(ids[1]);
    const double bx = b[0], by = b[1];
    const double* d = uv->GetTuple2(ids[2]);
    const double area = 0.5 * ((bx - ax) * (d[1] - ay) - (d[0] - ax) * (by - ay));
    total += area;
    region += inRegion[c] ? area : 0.0;
  }
  return region / total;
}

double HoleArea(vtkPolyData* output, int label)
{
  // Shoelace area of the loop from its boundary edges (the directed edges of
  // the counter-clockwise faces without a reverse twin), which need not be
  // star-shaped: the refinement moves hole vertices freely.
  auto* labels = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("BoundaryLoop"));
  vtkDataArray* uv = output->GetPointData()->GetTCoords();
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    output->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      edges.emplace(ids->GetId(k), ids->GetId((k + 1) % ids->GetNumberOfIds()));
    }
  }
  double area = 0.0;
  for (const auto& [i, j] : edges)
  {
    if (labels->GetValue(i) == label && labels->GetValue(j) == label && !edges.count({ j, i }))
    {
      area += uv->GetComponent(i, 0) * uv->GetComponent(j, 1) -
        uv->GetComponent(j, 0) * uv->GetComponent(i, 1);
    }
  }
  return 0.5 * std::abs(area);
}

class OMTAreaPreservingFilter : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Input = CurvedDomain();
    this->Conformal->SetInputData(this->Input);
    this->Conformal->Update();
    ASSERT_EQ(this->Conformal->GetStatus(), 0) << this->Conformal->GetStatusMessage();
  }
  vtkPolyData* Run(vtkOMTAreaPreserving* filter)
  {
    filter->SetInputConnection(this->Conformal->GetOutputPort());
    filter->Update();
    EXPECT_EQ(filter->GetStatus(), 0) << filter->GetStatusMessage();
    return filter->GetOutput();
  }
  vtkSmartPointer<vtkPolyData> Input;
  vtkNew<vtkRicciFlowCircleDomain> Conformal;
};

TEST_F(OMTAreaPreservingFilter, PreservesAreaAndKeepsTheConformalMap)
{
  vtkNew<vtkOMTAreaPreserving> filter;
  vtkPolyData* output = this->Run(filter);
  auto field = [&](const char* name)
  {
    return vtkDataArray::SafeDownCast(output->GetFieldData()->GetAbstractArray(name))->GetTuple1(0);
  };
  EXPECT_LE(field("OMTMaxRelativeAreaError"), 1e-8);
  EXPECT_EQ(field("InvertedFaces"), 0.0);
  EXPECT_LE(field("AreaRatioStd"), 0.04);
  EXPECT_TRUE(output->GetPointData()->GetArray("ConformalTCoords"));
  EXPECT_TRUE(output->GetFieldData()->GetAbstractArray("HoleRadii")); // stage 1 kept
}

TEST_F(OMTAreaPreservingFilter, HoleScaleTwoDoublesThatHole)
{
  vtkNew<vtkOMTAreaPreserving> plain;
  const double before = HoleArea(this->Run(plain), 2);
  const double other = HoleArea(plain->GetOutput(), 1);
  vtkNew<vtkOMTAreaPreserving> scaled;
  scaled->SetHoleScale(1, 2.0); // inner loop 2
  vtkPolyData* output = this->Run(scaled);
  EXPECT_NEAR(HoleArea(output, 2) / before, 2.0, 0.02);
  EXPECT_NEAR(HoleArea(output, 1) / other, 1.0, 0.02);
}

TEST_F(OMTAreaPreservingFilter, ImportanceFourQuadruplesTheRegionsShare)
{
  // Region: the faces with x > 0.2, by a cell array and by a point array.
  const vtkIdType cells = this->Input->GetNumberOfCells();
  std::vector<bool> region(cells);
  vtkNew<vtkDoubleArray> cellImportance;
  cellImportance->SetName("Importance");
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    this->Input->GetCellPoints(c, n, ids);
    double x = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      x += this->Input->GetPoint(ids[k])[0] / 3.0;
    }
    region[c] = x > 0.2;
    cellImportance->InsertNextValue(region[c] ? 4.0 : 1.0);
  }
  vtkNew<vtkOMTAreaPreserving> plain;
  const double share = MapAreaShare(this->Run(plain), region);
  // Expected share with the region's targets times 4.
  const double expected = 4.0 * share / (4.0 * share + (1.0 - share));

  this->Input->GetCellData()->AddArray(cellImportance);
  this->Conformal->Modified();
  vtkNew<vtkOMTAreaPreserving> weighted;
  weighted->UseImportanceArrayOn();
  weighted->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Importance");
  EXPECT_NEAR(MapAreaShare(this->Run(weighted), region) / expected, 1.0, 0.02);

  // A non-positive importance is an error with an empty output.
  cellImportance->SetValue(0, 0.0);
  cellImportance->Modified();
  this->Conformal->Modified();
  weighted->GlobalWarningDisplayOff();
  weighted->Update();
  EXPECT_EQ(weighted->GetStatus(), vtkParameterizationFilter::StatusInvalidParameter);
  EXPECT_EQ(weighted->GetOutput()->GetNumberOfPoints(), 0);
}

TEST_F(OMTAreaPreservingFilter, RawSurfaceRunsStageOneFirst)
{
  vtkNew<vtkOMTAreaPreserving> filter;
  filter->SetInputData(this->Input);
  filter->Update();
  ASSERT_EQ(filter->GetStatus(), 0) << filter->GetStatusMessage();
  vtkNew<vtkOMTAreaPreserving> chained;
  vtkPolyData* viaPipeline = this->Run(chained);
  vtkDataArray* a = filter->GetOutput()->GetPointData()->GetTCoords();
  vtkDataArray* b = viaPipeline->GetPointData()->GetTCoords();
  ASSERT_TRUE(a && b);
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    worst = std::max(worst,
      std::hypot(a->GetComponent(i, 0) - b->GetComponent(i, 0),
        a->GetComponent(i, 1) - b->GetComponent(i, 1)));
  }
  EXPECT_LT(worst, 1e-9);
}
} // namespace
