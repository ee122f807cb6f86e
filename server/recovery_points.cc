#include "server/recovery_points.h"

namespace foothold::server {

void RecoveryPoints::Fill(const Eigen::VectorXd& q,
                          google::protobuf::Map<std::string, v1::Vec2>* out) const {
  const std::vector<Eigen::Vector2d> positions = points_.Positions(q);
  for (int i = 0; i < points_.size(); ++i) {
    v1::Vec2& v = (*out)[points_.names()[i]];
    v.set_x(positions[i].x());
    v.set_y(positions[i].y());
  }
}

}  // namespace foothold::server
