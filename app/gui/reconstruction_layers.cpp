#include "app/gui/reconstruction_layers.hpp"

#include <QColor>

#include "widgets/cloud_layer.hpp"
#include "widgets/colour_map.hpp"
#include "widgets/mesh_layer.hpp"
#include "widgets/occupancy_layer.hpp"
#include "widgets/trajectory_layer.hpp"
#include "widgets/viewport.hpp"

namespace wl::gui {

ReconstructionLayers::ReconstructionLayers(widgets::Viewport* viewport, QObject* parent)
    : QObject(parent),
      viewport_(viewport),
      map_(new widgets::CloudLayer(tr("Merged map"), viewport)),
      dense_(new widgets::CloudLayer(tr("Dense cloud"), viewport)),
      trajectory_(new widgets::TrajectoryLayer(tr("Trajectory"), viewport)),
      occupancy_(new widgets::OccupancyLayer(tr("Occupancy"), viewport)),
      mesh_(new widgets::MeshLayer(tr("Mesh"), viewport)),
      tuning_(new widgets::CloudLayer(tr("Sonar (tuning)"), viewport)) {
  map_->setObjectName(QStringLiteral("mapLayer"));
  dense_->setObjectName(QStringLiteral("denseLayer"));
  trajectory_->setObjectName(QStringLiteral("trajectoryLayer"));
  occupancy_->setObjectName(QStringLiteral("occupancyLayer"));
  mesh_->setObjectName(QStringLiteral("meshLayer"));
  tuning_->setObjectName(QStringLiteral("tuningLayer"));
  // The map in one colour, bigger points (it is sparse); the dense cloud by height. Only
  // the dense cloud keeps a scalar bar (right), the occupancy grid has its own (left).
  map_->setColouring(widgets::CloudColouring::Uniform);
  map_->setUniformColour(QColor(255, 200, 90));
  map_->setPointSize(3.0);
  map_->setScalarBarVisible(false);
  dense_->setColouring(widgets::CloudColouring::Height);
  dense_->setPointSize(1.5);
  trajectory_->setLineWidth(3.0);
  // The re-projected sonar in the sonar's colour of colour-by-source, drawn large enough
  // to read against the LiDAR model while the sliders move.
  tuning_->setColouring(widgets::CloudColouring::Uniform);
  const auto sonar = widgets::sourceRgb(static_cast<std::uint8_t>(PointSource::Sonar));
  tuning_->setUniformColour(QColor(sonar[0], sonar[1], sonar[2]));
  tuning_->setPointSize(3.0);
  tuning_->setScalarBarVisible(false);
  for (widgets::Layer* l : layers()) viewport_->addLayer(l);
}

ReconstructionLayers::~ReconstructionLayers() = default;

QList<widgets::Layer*> ReconstructionLayers::layers() const {
  return {map_, dense_, trajectory_, occupancy_, mesh_, tuning_};
}

void ReconstructionLayers::show(std::shared_ptr<const ReconstructionResult> r) {
  result_ = std::move(r);
  if (!result_) {
    clear();
    return;
  }
  map_->setCloud(result_->map);
  dense_->setCloud(result_->dense);
  std::vector<std::size_t> marked;
  trajectory_->setTrajectory(result_->trajectoryWithRejected(&marked), marked);
  trajectory_->setLostIntervals(result_->lost_intervals);
  if (result_->hasOccupancy() && result_->voxel_size_m > 0)
    occupancy_->setVoxels(result_->occupancy_centres, result_->occupancy_probability,
                          result_->voxel_size_m);
  else
    occupancy_->setVoxels(PointCloud{}, {}, 1.0);
  if (result_->mesh)
    mesh_->setMesh(*result_->mesh);
  else
    mesh_->setMesh(TriangleMesh{});
  if (!defaults_applied_) {
    // First result of an input: the trajectory and the most finished product (mesh, else
    // occupancy, else dense cloud, else map); the others one click away in the list. Later
    // results keep the user's choice.
    widgets::Layer* best = mesh_->bounds()        ? static_cast<widgets::Layer*>(mesh_)
                           : occupancy_->bounds() ? static_cast<widgets::Layer*>(occupancy_)
                           : dense_->bounds()     ? static_cast<widgets::Layer*>(dense_)
                                                  : static_cast<widgets::Layer*>(map_);
    for (widgets::Layer* l :
         {static_cast<widgets::Layer*>(map_), static_cast<widgets::Layer*>(dense_),
          static_cast<widgets::Layer*>(occupancy_), static_cast<widgets::Layer*>(mesh_)})
      l->setVisible(l == best);
    trajectory_->setVisible(true);
    defaults_applied_ = true;
  }
  emit shown();
}

void ReconstructionLayers::clear() {
  result_.reset();
  defaults_applied_ = false;
  map_->setCloud(PointCloud{});
  dense_->setCloud(PointCloud{});
  trajectory_->setTrajectory(Trajectory{});
  occupancy_->setVoxels(PointCloud{}, {}, 1.0);
  mesh_->setMesh(TriangleMesh{});
  tuning_->setCloud(PointCloud{});
  emit shown();
}

void ReconstructionLayers::setColourBySource(bool on) {
  by_source_ = on;
  dense_->setColouring(on ? widgets::CloudColouring::Source : widgets::CloudColouring::Height);
  occupancy_->setColouring(on ? widgets::OccupancyColouring::Source
                              : widgets::OccupancyColouring::Probability);
  mesh_->setColourBySource(on);
}

void ReconstructionLayers::setThreshold(double p) { occupancy_->setThreshold(p); }

double ReconstructionLayers::threshold() const { return occupancy_->threshold(); }

QString ReconstructionLayers::detail(widgets::Layer* layer) const {
  if (!result_ || !layer->bounds()) return {};
  if (layer == map_) return tr("%L1 points").arg(map_->pointCount());
  if (layer == dense_) {
    if (result_->dense.size() < result_->dense_points_in_file)
      return tr("%L1 of %L2 points").arg(dense_->pointCount()).arg(result_->dense_points_in_file);
    return tr("%L1 points").arg(dense_->pointCount());
  }
  if (layer == trajectory_)
    return trajectory_->lostCount() == 0 ? tr("%L1 poses, %L2 rejected")
                                               .arg(result_->trajectory.size())
                                               .arg(trajectory_->rejectedCount())
                                         : tr("%L1 poses, %L2 rejected, track lost %L3 time(s)")
                                               .arg(result_->trajectory.size())
                                               .arg(trajectory_->rejectedCount())
                                               .arg(trajectory_->lostCount());
  if (layer == occupancy_)
    return tr("%L1 of %L2 voxels").arg(occupancy_->shownVoxelCount()).arg(occupancy_->voxelCount());
  if (layer == mesh_) return tr("%L1 faces").arg(mesh_->faceCount());
  if (layer == tuning_) return tr("%L1 detections").arg(tuning_->pointCount());
  return {};
}

}  // namespace wl::gui
