#include "potentials/axis_shapes.h"

#include <sstream>

#include "imp/config_node.h"

namespace imp::potentials {

double Norm2(const Mat2& Kp) { return Eigen::JacobiSVD<Mat2>(Kp).singularValues()(0); }

void AllowOnly(const ConfigNode* params, std::initializer_list<const char*> allowed) {
  if (params != nullptr) params->AllowOnly(allowed);
}

Vec2 AxisValues(const ConfigNode* params, const char* key, const Vec2& fallback, double lo,
                bool lo_open, double hi) {
  if (params == nullptr || !params->Has(key)) return fallback;
  const ConfigNode n = (*params)[key];
  const Vec2 v = n.IsSequence() ? n.AsVec2() : Vec2::Constant(n.AsDouble());
  for (int i = 0; i < 2; ++i) {
    if ((lo_open ? v(i) <= lo : v(i) < lo) || v(i) > hi) {
      std::ostringstream s;
      s << "must lie in " << (lo_open ? "(" : "[") << lo << ", " << hi << "], got " << v(i);
      n.Fail(s.str());
    }
  }
  return v;
}

}  // namespace imp::potentials
