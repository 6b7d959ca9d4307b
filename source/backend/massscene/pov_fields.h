// Section 4's inputs, answered by POV-Ray: a density from a function or a
// pigment, a region from an object's inside test, a curve from a spline.
// Each owns what it was given and frees it.
#ifndef POVRAY_BACKEND_MASSSCENE_POV_FIELDS_H
#define POVRAY_BACKEND_MASSSCENE_POV_FIELDS_H

#include <vector>

#include "massscene/avoid_filter.h"
#include "massscene/density_filter.h"
#include "massscene/placement/arc_length.h"

namespace pov
{

class FunctionVM;
class FPUContext;
typedef unsigned int FUNCTION;   // as parse.h has them
typedef FUNCTION * FUNCTION_PTR;

// density FUNCTION: f(x, y, z) with the point's coordinates as its first parameters.
class PovFunctionDensity : public massscene::DensityField
{
	public:
		// Takes ownership of fn (as Parse_Function or Copy_Function made it).
		PovFunctionDensity(FunctionVM *vm, FPUContext *context, FUNCTION_PTR fn);
		~PovFunctionDensity() override;
		double at(const massscene::Vec3& p) const override;
		unsigned int parameters() const { return parameter_count; }

	private:
		FunctionVM *vm;
		FPUContext *context;
		FUNCTION_PTR fn;
		unsigned int parameter_count;
};

// density PIGMENT: the grey value (.gray) of its colour, no lighting.
class PovPigmentDensity : public massscene::DensityField
{
	public:
		// Takes ownership of the pigment, which must be post-processed.
		PovPigmentDensity(PIGMENT *pigment, TraceThreadData *thread);
		~PovPigmentDensity() override;
		double at(const massscene::Vec3& p) const override;

	private:
		PIGMENT *pigment;
		TraceThreadData *thread;
};

// avoid OBJECT: POV-Ray's inside test.
class PovRegion : public massscene::Region
{
	public:
		// Takes ownership of the object.
		PovRegion(ObjectPtr object, TraceThreadData *thread);
		~PovRegion() override;
		bool inside(const massscene::Vec3& p) const override;

	private:
		ObjectPtr object;
		TraceThreadData *thread;
};

// along SPLINE: the spline's value (x, y, z; missing terms 0) at a parameter.
class PovSplineCurve : public massscene::Curve
{
	public:
		// Takes a reference to the spline and releases it.
		explicit PovSplineCurve(SPLINE *spline);
		~PovSplineCurve() override;
		massscene::Vec3 at(double t) const override;
		// The keys' parameters, in increasing order without repeats.
		std::vector<double> keys() const;

	private:
		SPLINE *spline;
};

}

#endif
