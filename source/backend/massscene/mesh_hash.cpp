// The mesh parser's vertex, normal, uv and texture tables (patch 0012), in
// time linear in the triangles. Upstream chained the points in 1000 buckets,
// so a mesh of n triangles took time in n^2 / 1000. The results are
// upstream's exactly: a point merges with the latest point of its own bucket
// (upstream's hash) within EPSILON per component, and a texture with the same
// pointer.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"

#include <climits>
#include <unordered_map>

#include "backend/shape/mesh.h"
#include "backend/texture/texture.h"
#include "base/pov_err.h"
#include "massscene/epsilon_point_index.h"

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

struct Mesh_Hash_Tables
{
	Mesh_Hash_Tables() : Vertices(EPSILON), Normals(EPSILON), UVs(EPSILON) {}

	massscene::EpsilonPointIndex<SNGL, 3> Vertices;
	massscene::EpsilonPointIndex<SNGL, 3> Normals;
	massscene::EpsilonPointIndex<DBL, 2> UVs;
	std::unordered_map<const TEXTURE *, int> Textures;
};

namespace
{

const int UPSTREAM_HASH_SIZE = 1000;

// Upstream's bucket of a point, which a match must share.
unsigned Upstream_Bucket(const SNGL_VECT P)
{
	return (unsigned)((int)(326.0*P[X])^(int)(694.7*P[Y])^(int)(1423.6*P[Z])) % UPSTREAM_HASH_SIZE;
}

unsigned Upstream_Bucket(const UV_VECT P)
{
	return (unsigned)((int)(326.0*P[U])^(int)(694.7*P[V])) % UPSTREAM_HASH_SIZE;
}

// Upstream's growth of the element list: doubling, with its message.
template <typename Element>
void Make_Room(int *Number, int *Max, Element **Elements)
{
	if ((*Number) < (*Max))
		return;
	if ((*Max) >= INT_MAX/2)
		throw POV_EXCEPTION_STRING("Too many normals/vertices in mesh.");
	(*Max) *= 2;
	(*Elements) = reinterpret_cast<Element *>(POV_REALLOC((*Elements), (*Max)*sizeof(Element), "mesh data"));
}

int Find_Or_Add(massscene::EpsilonPointIndex<SNGL, 3>& Index, int *Number, int *Max, SNGL_VECT **Elements, const VECTOR aPoint)
{
	SNGL_VECT P;
	Assign_Vector(P, aPoint);
	const massscene::EpsilonPointIndex<SNGL, 3>::Point Key = {{P[X], P[Y], P[Z]}};
	const unsigned Bucket = Upstream_Bucket(P);
	const int Found = Index.find(Key, Bucket);
	if (Found >= 0)
		return Found;
	Make_Room(Number, Max, Elements);
	Assign_Vector((*Elements)[*Number], P);
	Index.add(Key, Bucket);  // numbered as the elements are: both start at 0 with this mesh
	return (*Number)++;
}

}

void Mesh::Create_Mesh_Hash_Tables()
{
	delete Hash_Tables;
	Hash_Tables = new Mesh_Hash_Tables();
}

void Mesh::Destroy_Mesh_Hash_Tables()
{
	delete Hash_Tables;
	Hash_Tables = NULL;
}

int Mesh::Mesh_Hash_Vertex(int *Number_Of_Vertices, int *Max_Vertices, SNGL_VECT **Vertices, const VECTOR Vertex)
{
	return Find_Or_Add(Hash_Tables->Vertices, Number_Of_Vertices, Max_Vertices, Vertices, Vertex);
}

int Mesh::Mesh_Hash_Normal(int *Number_Of_Normals, int *Max_Normals, SNGL_VECT **Normals, const VECTOR S_Normal)
{
	return Find_Or_Add(Hash_Tables->Normals, Number_Of_Normals, Max_Normals, Normals, S_Normal);
}

int Mesh::Mesh_Hash_UV(int *Number, int *Max, UV_VECT **Elements, const UV_VECT aPoint)
{
	const massscene::EpsilonPointIndex<DBL, 2>::Point Key = {{aPoint[U], aPoint[V]}};
	const unsigned Bucket = Upstream_Bucket(aPoint);
	const int Found = Hash_Tables->UVs.find(Key, Bucket);
	if (Found >= 0)
		return Found;
	Make_Room(Number, Max, Elements);
	Assign_UV_Vect((*Elements)[*Number], aPoint);
	Hash_Tables->UVs.add(Key, Bucket);
	return (*Number)++;
}

int Mesh::Mesh_Hash_Texture(int *Number_Of_Textures, int *Max_Textures, TEXTURE ***Textures, TEXTURE *Texture)
{
	if (Texture == NULL)
		return -1;
	std::unordered_map<const TEXTURE *, int>::const_iterator Found = Hash_Tables->Textures.find(Texture);
	if (Found != Hash_Tables->Textures.end())
		return Found->second;
	if ((*Number_Of_Textures) >= (*Max_Textures))
	{
		if ((*Max_Textures) >= INT_MAX/2)
			throw POV_EXCEPTION_STRING("Too many textures in mesh.");
		(*Max_Textures) *= 2;
		(*Textures) = reinterpret_cast<TEXTURE **>(POV_REALLOC((*Textures), (*Max_Textures)*sizeof(TEXTURE *), "mesh data"));
	}
	(*Textures)[*Number_Of_Textures] = Copy_Texture_Pointer(Texture);
	Hash_Tables->Textures[Texture] = *Number_Of_Textures;
	return (*Number_Of_Textures)++;
}

}
