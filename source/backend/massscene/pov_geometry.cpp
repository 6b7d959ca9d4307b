// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/massscene/pov_geometry.h"

#include <algorithm>
#include <typeinfo>

#include "backend/math/vector.h"
#include "backend/scene/objects.h"
#include "backend/scene/threaddata.h"
#include "backend/shape/csg.h"
#include "backend/texture/pigment.h"

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

namespace
{
void To_Vector(VECTOR out, const massscene::Vec3& v) { out[X] = v.x; out[Y] = v.y; out[Z] = v.z; }
massscene::Vec3 From_Vector(const VECTOR v) { return massscene::Vec3{v[X], v[Y], v[Z]}; }

// The primitive of a CSG tree whose texture applies at a point inside it.
ObjectPtr Leaf_Containing(ObjectPtr object, const VECTOR p, TraceThreadData *thread)
{
	CSG *csg = dynamic_cast<CSG *>(object);
	if (csg == NULL)
		return object;
	for (vector<ObjectPtr>::iterator child = csg->children.begin(); child != csg->children.end(); ++child)
		if (Inside_Object(p, *child, thread))
			return Leaf_Containing(*child, p, thread);
	return object;
}

// The ray as Intersect_BBox wants it.
struct BBox_Ray
{
	BBOX_VECT origin, invdir;
	ObjectBase::BBoxDirection variant;

	explicit BBox_Ray(const Ray& ray)
	{
		Assign_Vector(origin, ray.Origin);
		invdir[X] = 1.0 / ray.Direction[X]; invdir[Y] = 1.0 / ray.Direction[Y]; invdir[Z] = 1.0 / ray.Direction[Z];
		variant = (ObjectBase::BBoxDirection)
			((int(invdir[X] < 0.0) << 2) | (int(invdir[Y] < 0.0) << 1) | int(invdir[Z] < 0.0));
	}
};

// The hits of object along the ray within t_max, pushed on stack, as
// Find_Intersection gathers them, except that a plain union (not a merge, no
// clipped_by) skips the members whose bounding box the ray misses: POV-Ray's
// union tries every member, leaving the culling to the render's bounding
// hierarchy, which a layout's rays do not go through. A body of a few
// members with a torus among them spent most of its layout time in the
// torus's quartic for rays nowhere near it.
bool Gather_Hits(ObjectPtr object, const Ray& ray, const BBox_Ray& box_ray, DBL t_max, IStack& stack,
                 TraceThreadData *thread)
{
	if (!object->Intersect_BBox(box_ray.variant, box_ray.origin, box_ray.invdir, t_max))
		return false;
	if (!object->Bound.empty() && !Ray_In_Bound(ray, object->Bound, thread))
		return false;
	// typeid, not dynamic_cast: exactly a union (a merge is a CSGUnion too),
	// and cheap enough to ask on every ray.
	if (object->Clip.empty() && typeid(*object) == typeid(CSGUnion))
	{
		bool found = false;
		const vector<ObjectPtr>& children = static_cast<CSGUnion *>(object)->children;
		for (vector<ObjectPtr>::const_iterator child = children.begin(); child != children.end(); ++child)
			if (Gather_Hits(*child, ray, box_ray, t_max, stack, thread))
				found = true;
		return found;
	}
	return object->All_Intersections(ray, stack, thread);
}

// The plain texture that gives the pigment; pattern-blended textures
// (texture_map and friends) contribute their first entry.
const TEXTURE *Plain_Texture(const TEXTURE *texture)
{
	while (texture != NULL && texture->Type != PLAIN_PATTERN)
	{
		if (texture->Blend_Map == NULL || texture->Blend_Map->Number_Of_Entries == 0)
			return NULL;
		texture = texture->Blend_Map->Blend_Map_Entries[0].Vals.Texture;
	}
	return texture;
}
}

PovGeometry::PovGeometry(ObjectPtr object, TraceThreadData *thread) : object(object), thread(thread) {}

massscene::Box PovGeometry::bounds() const
{
	const BBOX& box = object->BBox;
	massscene::Box result;
	result.min = massscene::Vec3{box.Lower_Left[X], box.Lower_Left[Y], box.Lower_Left[Z]};
	result.max = massscene::Vec3{box.Lower_Left[X] + box.Lengths[X], box.Lower_Left[Y] + box.Lengths[Y],
	                             box.Lower_Left[Z] + box.Lengths[Z]};
	return result;
}

bool PovGeometry::inside(const massscene::Vec3& p) const
{
	VECTOR point;
	To_Vector(point, p);
	return Inside_Object(point, object, thread);
}

massscene::Hit PovGeometry::To_Hit(Intersection& isect) const
{
	massscene::Hit hit;
	hit.t = isect.Depth;
	hit.point = From_Vector(isect.IPoint);
	VECTOR normal;
	isect.Object->Normal(normal, &isect, thread);
	hit.normal = From_Vector(normal);
	hit.part = isect.Object;
	return hit;
}

bool PovGeometry::first_hit(const massscene::Vec3& origin, const massscene::Vec3& unit_dir, double t_max,
                            massscene::Hit& out) const
{
	VECTOR o, d;
	To_Vector(o, origin);
	To_Vector(d, unit_dir);
	Ray ray(o, d, Ray::OtherRay);
	IStack stack(thread->stackPool);
	if (!Gather_Hits(object, ray, BBox_Ray(ray), t_max, stack, thread))
		return false;
	// As Find_Intersection: the nearest hit at MIN_ISECT_DEPTH or beyond.
	bool found = false;
	DBL closest = t_max;
	Intersection nearest;
	while (stack->size() > 0)
	{
		const Intersection& isect = stack->top();
		if (isect.Depth >= MIN_ISECT_DEPTH && isect.Depth <= t_max && (!found || isect.Depth < closest))
		{
			nearest = isect;
			closest = isect.Depth;
			found = true;
		}
		stack->pop();
	}
	if (!found)
		return false;
	out = To_Hit(nearest);
	return true;
}

void PovGeometry::all_hits(const massscene::Vec3& origin, const massscene::Vec3& unit_dir, double t_max,
                           std::vector<massscene::Hit>& out) const
{
	out.clear();
	VECTOR o, d;
	To_Vector(o, origin);
	To_Vector(d, unit_dir);
	Ray ray(o, d, Ray::OtherRay);

	IStack stack(thread->stackPool);
	if (Gather_Hits(object, ray, BBox_Ray(ray), t_max, stack, thread))
	{
		while (stack->size() > 0)
		{
			Intersection& isect = stack->top();
			if (isect.Depth >= MIN_ISECT_DEPTH && isect.Depth <= t_max)
				out.push_back(To_Hit(isect));
			stack->pop();
		}
	}
	std::sort(out.begin(), out.end(),
	          [](const massscene::Hit& a, const massscene::Hit& b) { return a.t < b.t; });
}

massscene::Colour PovGeometry::colour(const massscene::Vec3& p, const void *part) const
{
	VECTOR point;
	To_Vector(point, p);
	ObjectPtr leaf = (part != NULL) ? static_cast<ObjectPtr>(const_cast<void *>(part))
	                                : Leaf_Containing(object, point, thread);
	const TEXTURE *texture = Plain_Texture(leaf->Texture);
	massscene::Colour result{0, 0, 0, 0, 0};
	if (texture == NULL || texture->Pigment == NULL)
		return result;

	Intersection isect(0.0, point, leaf);
	VECTOR up = {0.0, 1.0, 0.0};
	Ray ray(point, up, Ray::OtherRay);
	Colour colour;
	Compute_Pigment(colour, texture->Pigment, point, &isect, &ray, thread);
	result = massscene::Colour{colour.red(), colour.green(), colour.blue(), colour.filter(), colour.transm()};
	return result;
}

bool Is_Unbounded(ObjectPtr object)
{
	if (Test_Flag(object, INFINITE_FLAG))
		return true;
	for (int axis = X; axis <= Z; ++axis)
		if (object->BBox.Lengths[axis] >= CRITICAL_LENGTH)
			return true;
	return false;
}

bool Has_Unbounded_Solid(ObjectPtr object)
{
	if (Is_Unbounded(object))
		return true;
	// An extent is that of the shape, not of its solid: look at inversion.
	if (const CSGIntersection *intersection = dynamic_cast<const CSGIntersection *>(object))
	{
		for (size_t i = 0; i < intersection->children.size(); ++i)
			if (!Has_Unbounded_Solid(intersection->children[i]))
				return false;
		return !intersection->children.empty();
	}
	if (const CSG *csg = dynamic_cast<const CSG *>(object)) // union, merge: the inversion is in the members
	{
		for (size_t i = 0; i < csg->children.size(); ++i)
			if (Has_Unbounded_Solid(csg->children[i]))
				return true;
		return false;
	}
	return Test_Flag(object, INVERTED_FLAG) && !(object->Type & PATCH_OBJECT);
}

ObjectPtr Find_Part_Without_Inside(ObjectPtr object)
{
	if ((object->Type & PATCH_OBJECT) && !(object->Type & LIGHT_SOURCE_OBJECT)) // a light_source is no surface
		return object;
	if (const CSG *csg = dynamic_cast<const CSG *>(object))
		for (size_t i = 0; i < csg->children.size(); ++i)
			if (ObjectPtr part = Find_Part_Without_Inside(csg->children[i]))
				return part;
	return NULL;
}

}
