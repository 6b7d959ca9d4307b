#include "massscene/density_filter.h"

namespace massscene {

double clamp_density(double d) {
    if (!(d > 0)) return 0;  // NaN too
    return d < 1 ? d : 1;
}

bool keep_by_density(const DensityField& field, const Vec3& p, UniformSource& uniforms) {
    const double u = uniforms.next();
    const double d = clamp_density(field.at(p));
    return d >= 1 || u < d;
}

}  // namespace massscene
