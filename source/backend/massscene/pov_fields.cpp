// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/massscene/pov_fields.h"

#include <algorithm>

#include "backend/colour/colour.h"
#include "backend/math/splines.h"
#include "backend/parser/parse.h"
#include "backend/scene/objects.h"
#include "backend/texture/pigment.h"
#include "backend/vm/fnpovfpu.h"

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

PovFunctionDensity::PovFunctionDensity(FunctionVM *vm, FPUContext *context, FUNCTION_PTR fn)
	: vm(vm), context(context), fn(fn), parameter_count(vm->GetFunction(*fn)->parameter_cnt)
{
}

PovFunctionDensity::~PovFunctionDensity()
{
	Parser::Destroy_Function(vm, fn);
}

double PovFunctionDensity::at(const massscene::Vec3& p) const
{
	const DBL xyz[3] = { p.x, p.y, p.z };
	for (unsigned int i = 0; i < parameter_count && i < 3; ++i)
		context->SetLocal(i, xyz[i]);
	return POVFPU_Run(context, *fn);
}

PovPigmentDensity::PovPigmentDensity(PIGMENT *pigment, TraceThreadData *thread) : pigment(pigment), thread(thread)
{
}

PovPigmentDensity::~PovPigmentDensity()
{
	Destroy_Pigment(pigment);
}

// As a pigment function evaluates it (function { pigment { ... } }): no
// intersection and no ray, so patterns that need one (uv_mapping) are
// POV-Ray's own error instead of reading an object that is not there.
double PovPigmentDensity::at(const massscene::Vec3& p) const
{
	VECTOR point = { p.x, p.y, p.z };
	Colour colour;
	Compute_Pigment(colour, pigment, point, NULL, NULL, thread);
	return GREY_SCALE3(colour.red(), colour.green(), colour.blue());
}

PovRegion::PovRegion(ObjectPtr object, TraceThreadData *thread) : object(object), thread(thread)
{
}

PovRegion::~PovRegion()
{
	Destroy_Object(object);
}

bool PovRegion::inside(const massscene::Vec3& p) const
{
	VECTOR point = { p.x, p.y, p.z };
	return Inside_Object(point, object, thread);
}

PovSplineCurve::PovSplineCurve(SPLINE *spline) : spline(spline)
{
	Acquire_Spline_Reference(spline);
}

PovSplineCurve::~PovSplineCurve()
{
	Release_Spline_Reference(spline);
}

massscene::Vec3 PovSplineCurve::at(double t) const
{
	EXPRESS v = { 0.0, 0.0, 0.0, 0.0, 0.0 };
	int terms = 0;
	Get_Spline_Val(spline, t, v, &terms);
	return massscene::Vec3(v[0], terms > 1 ? v[1] : 0.0, terms > 2 ? v[2] : 0.0);
}

std::vector<double> PovSplineCurve::keys() const
{
	std::vector<double> keys;
	for (int i = 0; i < spline->Number_Of_Entries; ++i)
		keys.push_back(spline->SplineEntries[i].par);
	std::sort(keys.begin(), keys.end());
	keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
	return keys;
}

}
