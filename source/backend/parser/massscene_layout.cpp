// #layout { PLACEMENT count N ... macro MACRO_NAME }: parser glue.
//
// The directive reads as its verbs: Parse_Placement, Parse_Keywords (into
// massscene::LayoutParams), Start (a massscene::LayoutRun on the object,
// through PovGeometry). The layout then lives on Cond_Stack as LAYOUT_COND:
// each candidate point becomes a Call_Macro of the author's macro, whose
// output goes wherever #layout stands; when the macro returns,
// Macro_Returned reads Accept, and Resume_Layout asks for the next
// candidate, until the run ends: Report, Publish_Into.
//
// Error policy: the glue checks what the author wrote and reports it as a
// parse error at the place it was written, "#layout: ..."; the engine throws
// only for broken preconditions, which Engine() turns into a parse error
// naming an internal error.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/parser/massscene_glue.h"

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "backend/colour/colour.h"
#include "backend/math/matrices.h"
#include "backend/massscene/pov_fields.h"
#include "backend/massscene/pov_geometry.h"
#include "backend/scene/objects.h"
#include "backend/shape/mesh.h"
#include "backend/support/randomsequences.h"
#include "backend/texture/pigment.h"
#include "massscene/deferred_points.h"
#include "massscene/layout_run.h"
#include "massscene/stable_stream.h"

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

namespace
{
const unsigned int kDefaultLayoutSeed = 0;
const double kProgressInterval = 2.0; // seconds between progress lines
// Tries between two polls of the cancel flag when candidates keep failing; a
// try costs microseconds (a costly isosurface ray: tens), far below 0.1 s.
const long kTriesPerSlice = 256;
const int kMaxLayoutMacroParameters = 5; // Point, Normal, Colour, Index, Accept
const int kMaxDeferredMacroParameters = 4; // no Accept: a deferred layout's points are fixed first
const double kLargestCount = 9.0e18;    // below LONG_MAX: count and tries convert exactly
// An `into` array's element: its pointer and the VECTOR it points to
// (24 bytes, 32 with the allocator's header).
const double kIntoBytesPerPoint = sizeof(void *) + 32.0;

// seed S: a private stream, the same sequence seed(S) would give.
class PrivateStream : public massscene::UniformSource
{
	public:
		explicit PrivateStream(unsigned int seed) : state(seed) {}
		double next() override { return POV_rand(state); }
	private:
		unsigned int state;
};

// stream RS: the parser's own stream; seed() may reallocate the table meanwhile.
class ParserStream : public massscene::UniformSource
{
	public:
		ParserStream(unsigned int **streams, int index) : streams(streams), index(index) {}
		double next() override { return POV_rand((*streams)[index]); }
	private:
		unsigned int **streams;
		int index;
};

double Seconds_Since(std::chrono::steady_clock::time_point start)
{
	return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The machine's physical memory in bytes, or 0 when unknown.
double Physical_Memory()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
	const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
	if (pages > 0 && page > 0)
		return (double)pages * (double)page;
#endif
	return 0.0;
}

// "1.5 GB", "240 MB"
std::string Bytes_Text(double bytes)
{
	const char *units[] = { "bytes", "kB", "MB", "GB", "TB", "PB" };
	int unit = 0;
	while (bytes >= 1000.0 && unit < 5) { bytes /= 1000.0; ++unit; }
	char text[32];
	snprintf(text, sizeof(text), unit == 0 ? "%.0f %s" : "%.3g %s", bytes, units[unit]);
	return text;
}

// The layout calls the macro as it was when #layout named it: its own copy,
// so an #undef or a redefinition inside the macro changes later uses of the
// name, not this layout (as a running macro keeps running).
Parser::POV_MACRO *Copy_Macro(const Parser::POV_MACRO& original)
{
	Parser::POV_MACRO *copy = reinterpret_cast<Parser::POV_MACRO *>(POV_MALLOC(sizeof(Parser::POV_MACRO), "macro"));
	*copy = original;
	copy->Macro_Name = POV_STRDUP(original.Macro_Name);
	if (original.Macro_Filename != NULL)
	{
		size_t length = 1;
		while (original.Macro_Filename[length - 1] != 0)
			++length;
		copy->Macro_Filename = reinterpret_cast<UCS2 *>(POV_MALLOC(length * sizeof(UCS2), "macro file name"));
		memcpy(copy->Macro_Filename, original.Macro_Filename, length * sizeof(UCS2));
	}
	for (int i = 0; i < original.Num_Of_Pars; ++i)
		copy->Par_Name[i] = POV_STRDUP(original.Par_Name[i]);
	return copy;
}

void Free_Macro(Parser::POV_MACRO *macro)
{
	if (macro == NULL)
		return;
	POV_FREE(macro->Macro_Name);
	if (macro->Macro_Filename != NULL)
		POV_FREE(macro->Macro_Filename);
	for (int i = 0; i < macro->Num_Of_Pars; ++i)
		POV_FREE(macro->Par_Name[i]);
	POV_FREE(macro);
}
}

class Parser::Layout_Session
{
	public:
		typedef Mass_Scene_State::Position Position;

		explicit Layout_Session(Parser& parser) : parser(parser), at(Mass_Scene_State::Here(parser)) {}
		~Layout_Session()
		{
			if (object != NULL)
				Destroy_Object(object);
			Free_Macro(macro);
		}

		// The verbs, in the order the directive reads.
		void Parse_Placement();   // { PLACEMENT OBJECT [METHOD [RADIUS]]
		void Parse_Keywords();    // count N ... macro M }
		void Start();             // the checks that need the whole block; the run
		bool Next_Candidate();    // answers the last candidate, draws the next; false at the end
		bool Next_Call();         // the next point for the macro: a candidate, or a deferred layout's next point
		void Call_Macro();        // the macro at the candidate
		void Macro_Returned();    // the macro's Accept
		void Report();            // the layout's line in the messages; stopping early
		long Add_To_Totals();     // for the summary of a #layout run many times
		void Report_Line();
		void Publish_Into();      // the `into` array

	private:
		void Parse_Object();
		void Parse_Spline();
		void Parse_Surface_Method();
		void Parse_Probe_Radius();
		long Parse_Whole(const char *keyword, double minimum, const char *rule);
		void Parse_Min_Distance();
		void Parse_Stream(bool is_seed);
		void Parse_Into();
		void Parse_Macro();
		int Next_Keyword();
		void Once(bool& given, const char *twice);
		// Section 4: density, avoid, rate, direction, grid, jitter, closed.
		bool Parse_Distribution_Keyword(int keyword);
		void Parse_Density();
		void Parse_Avoid();
		void Parse_Avoid_Points(const Position& avoid_at);
		void Parse_Rate();
		void Parse_Direction();
		void Parse_Grid();
		void Parse_Jitter();
		void Check_Distribution() const;
		void Start_Distribution();
		void Check_Storage() const;
		void Check_Section_5() const;
		void Place_All();
		void Report_Progress();
		void Warn_If_Macro_Redefined();
		SYM_ENTRY *Argument(int i);

		// Runs an engine call; a broken precondition becomes a parse error.
		template <typename Call>
		auto Engine(Call call) -> decltype(call())
		{
			try
			{
				return call();
			}
			catch (const pov_base::Exception&) { throw; } // a parse error of ours, or povray's
			catch (const std::bad_alloc&) { throw; }      // povray's "Out of memory", at the token
			catch (const std::exception& e)
			{
				Mass_Scene_State::Error_At(parser, at, "#layout: internal error of the layout engine (%s).", e.what());
			}
			throw std::logic_error("unreachable"); // Error_At does not return
		}

		Parser& parser;
		const Position at;   // the #layout directive
		Position placement_at;
		massscene::LayoutParams params;
		ObjectPtr object = NULL; // our post-processed copy
		std::unique_ptr<PovGeometry> geometry;
		std::unique_ptr<massscene::UniformSource> uniforms;
		std::unique_ptr<massscene::LayoutRun> run;
		// Section 4's inputs, alive as long as the run.
		std::unique_ptr<massscene::DensityField> density;
		std::vector<std::unique_ptr<PovRegion> > regions;
		massscene::AvoidFilter avoid;
		std::unique_ptr<PovSplineCurve> spline;
		std::unique_ptr<massscene::ArcLength> arc;
		bool count_given = false, tries_given = false, rate_given = false, grid_given = false, jitter_given = false,
		     closed_given = false, direction_given = false;
		Position rate_at, jitter_at;
		POV_MACRO *macro = NULL; // our copy
		std::string into;
		massscene::Candidate candidate;
		bool pending = false;  // the macro has the candidate
		bool accepted = true;
		bool warned_redefined = false;
		int macro_name_hash = -1; // get_hash_value of the macro's name, once
		unsigned long macros_defined_seen = 0; // Mass_Scene_State::macros_defined at the last look
		// Section 5: deferred, stable.
		bool deferred = false, stable = false, seed_given = false, stream_given = false, published = false;
		unsigned int seed_value = 0;
		Position deferred_at, stable_at, macro_at;
		massscene::DeferredPoints deferred_points; // a deferred layout's points, then its macro calls
		std::vector<long> deferred_numbers;        // their candidate numbers, for a stable Index
		std::size_t next_deferred = 0;
		bool placed = false;
		massscene::Colour colour;                  // a deferred point's Colour
		DBL index = 0;                             // the Index of the macro's call
		std::chrono::steady_clock::time_point start, last_progress, last_clock_read;
		int calls_until_clock = 1; // Report_Progress reads the clock only every so many calls when calls are quick
};

void Parser::Mass_Scene_State::Free_Layout::operator()(Layout_Session *session) const
{
	delete session;
}

// --- Parse_Placement -------------------------------------------------------

void Parser::Layout_Session::Parse_Placement()
{
	parser.Get_Token();
	if (parser.Token.Token_Id != LEFT_CURLY_TOKEN)
		parser.Parse_Error(LEFT_CURLY_TOKEN);

	parser.Get_Token();
	placement_at = Mass_Scene_State::Here(parser);
	const Token_Struct& token = parser.Token;
	if (token.Token_Id == FLOAT_FUNCT_TOKEN && token.Function_Id == INSIDE_TOKEN)
		params.placement = massscene::Placement::Inside;
	else if (token.Token_Id == ON_TOP_TOKEN)
		params.placement = massscene::Placement::OnTop;
	else if (token.Token_Id == ON_SURFACE_TOKEN)
		params.placement = massscene::Placement::SurfaceUniform;
	else if (token.Token_Id == ALONG_TOKEN)
	{
		params.placement = massscene::Placement::Along;
		Parse_Spline();
		return;
	}
	else
		parser.Error("#layout: the block must start with a placement: inside, on_top or on_surface, then the object; "
		             "or along, then a spline.");

	Parse_Object();
	if (massscene::on_surface(params.placement))
		Parse_Surface_Method();
}

void Parser::Layout_Session::Parse_Object()
{
	object = parser.Parse_Object();
	if (object == NULL)
	{
		parser.Get_Token();
		if (parser.Token.Token_Id == IDENTIFIER_TOKEN)
			parser.Error("#layout: '%s' is undeclared; the placement needs an object (an object identifier or an object statement).",
			             parser.Token.Token_String);
		parser.Error("#layout: expected an object (an identifier or an object statement) after the placement, not '%s'.",
		             parser.Token.Token_String);
	}
	if (Is_Unbounded(object))
		Mass_Scene_State::Error_At(parser, placement_at, "#layout: the object is unbounded (infinite, e.g. a plane); "
		                           "clip it or bound it, e.g. intersect it with a box.");
	if (params.placement == massscene::Placement::Inside && Has_Unbounded_Solid(object))
		Mass_Scene_State::Error_At(parser, placement_at, "#layout: the object's inside is unbounded (an inverse object, "
		                           "or a union with one); 'inside' needs a bounded solid: intersect it with a box.");
	if (massscene::on_surface(params.placement) && dynamic_cast<const Mesh *>(Find_Part_Without_Inside(object)) != NULL)
		Mass_Scene_State::Warning_At(parser, placement_at, "#layout: on_surface of a mesh without inside_vector: POV-Ray "
		                             "cannot tell its inside, so each Normal faces the side its ray came from, inward as "
		                             "often as not; give a closed mesh an inside_vector for outward normals.");
}

// along SPLINE: a spline identifier, of at least two keys.
void Parser::Layout_Session::Parse_Spline()
{
	parser.Get_Token();
	if (parser.Token.Token_Id != SPLINE_ID_TOKEN)
		parser.Error("#layout: 'along' needs a spline identifier (#declare S = spline { ... }), not '%s'.",
		             parser.Token.Token_String);
	spline.reset(new PovSplineCurve(reinterpret_cast<SPLINE *>(parser.Token.Data)));
	if (spline->keys().size() < 2)
		Mass_Scene_State::Error_At(parser, placement_at, "#layout: the spline after 'along' has %d key; a row needs at "
		                           "least two.", (int)spline->keys().size());
}

// [uniform | chord | probe [RADIUS]] right after on_surface OBJECT.
void Parser::Layout_Session::Parse_Surface_Method()
{
	parser.Get_Token();
	switch (parser.Token.Token_Id)
	{
		case UNIFORM_TOKEN: params.placement = massscene::Placement::SurfaceUniform; break;
		case CHORD_TOKEN:   params.placement = massscene::Placement::SurfaceChord;   break;
		case PROBE_TOKEN:   params.placement = massscene::Placement::SurfaceProbe; Parse_Probe_Radius(); break;
		case IDENTIFIER_TOKEN:
			parser.Error("#layout: unexpected '%s' after 'on_surface OBJECT'; expected a method (uniform, chord or probe) "
			             "or count, min_distance, tries, seed, stream, into, macro.", parser.Token.Token_String);
			break;
		default:
			parser.Unget_Token();
			break;
	}
}

// A RADIUS is whatever follows probe that is not the next keyword.
void Parser::Layout_Session::Parse_Probe_Radius()
{
	const Position probe_at = Mass_Scene_State::Here(parser);
	parser.Get_Token();
	const int id = parser.Token.Token_Id;
	const bool keyword = id == COUNT_TOKEN || id == MIN_DISTANCE_TOKEN || id == TRIES_TOKEN || id == STREAM_TOKEN ||
	                     id == INTO_TOKEN || id == MACRO_TOKEN || id == RIGHT_CURLY_TOKEN ||
	                     id == DENSITY_TOKEN || id == AVOID_TOKEN || id == RATE_TOKEN || id == DIRECTION_TOKEN ||
	                     id == GRID_TOKEN || id == JITTER_TOKEN || id == CLOSED_TOKEN ||
	                     id == DEFERRED_TOKEN || id == STABLE_TOKEN ||
	                     (id == FLOAT_FUNCT_TOKEN && parser.Token.Function_Id == SEED_TOKEN);
	parser.Unget_Token();
	if (keyword)
		return;
	params.probe_radius = parser.Parse_Float();
	if (!(params.probe_radius > 0.0))
		Mass_Scene_State::Error_At(parser, probe_at, "#layout: the probe RADIUS must be positive (it is %g).",
		                           params.probe_radius);
	if (!std::isfinite(params.probe_radius))
		Mass_Scene_State::Error_At(parser, probe_at, "#layout: the probe RADIUS must be a finite number (it is %g).",
		                           params.probe_radius);
}

// --- Parse_Keywords --------------------------------------------------------

void Parser::Layout_Session::Parse_Keywords()
{
	bool count = false, min_distance = false, tries = false, stream = false, into_given = false, macro_given = false;
	for (;;)
	{
		const int keyword = Next_Keyword();
		switch (keyword)
		{
			case SEED_TOKEN:
			case STREAM_TOKEN:
				Once(stream, "give 'seed' or 'stream' once");
				Parse_Stream(keyword == SEED_TOKEN);
				break;
			case COUNT_TOKEN:
				Once(count, "'count' given twice");
				if (rate_given)
					parser.Error("#layout: 'count' and 'rate' exclude each other: give the number of points or the rate.");
				count_given = true;
				params.count = Parse_Whole("count", 0.0, "a non-negative integer");
				break;
			case MIN_DISTANCE_TOKEN:
				Once(min_distance, "'min_distance' given twice");
				Parse_Min_Distance();
				break;
			case TRIES_TOKEN:
				Once(tries, "'tries' given twice");
				if (rate_given)
					parser.Error("#layout: 'tries' does not apply with 'rate': a rate ends by itself.");
				tries_given = true;
				params.tries = Parse_Whole("tries", 1.0, "an integer of at least 1");
				break;
			case INTO_TOKEN:
				Once(into_given, "'into' given twice");
				Parse_Into();
				break;
			case MACRO_TOKEN:
				Once(macro_given, "'macro' given twice");
				Parse_Macro();
				break;
			case DEFERRED_TOKEN:
				if (deferred)
					parser.Error("#layout: 'deferred' given twice.");
				deferred = true;
				deferred_at = Mass_Scene_State::Here(parser);
				break;
			case STABLE_TOKEN:
				if (stable)
					parser.Error("#layout: 'stable' given twice.");
				stable = true;
				stable_at = Mass_Scene_State::Here(parser);
				break;
			case RIGHT_CURLY_TOKEN:
				if (!count && params.placement == massscene::Placement::Along)
					parser.Error("#layout: 'count N' is missing; 'along' places N points along the spline.");
				if (!count && !grid_given && !rate_given)
					parser.Error("#layout: 'count N' is missing.");
				if (!macro_given)
					parser.Error("#layout: 'macro MACRO_NAME' is missing.");
				Check_Distribution();
				Check_Section_5();
				return;
			case END_OF_FILE_TOKEN:
				parser.Error("#layout: the end of the file came before the '}' closing the block.");
				break;
			case INSIDE_TOKEN:
			case ON_TOP_TOKEN:
			case ON_SURFACE_TOKEN:
				parser.Error("#layout: only one placement per layout.");
				break;
			case UNIFORM_TOKEN:
			case CHORD_TOKEN:
			case PROBE_TOKEN:
				parser.Error("#layout: '%s' must follow 'on_surface OBJECT' directly.", parser.Token.Token_String);
				break;
			default:
				if (Parse_Distribution_Keyword(keyword))
					break;
				parser.Error("#layout: unexpected '%s'; expected count, min_distance, tries, seed, stream, into, macro, "
				             "density, avoid, rate, direction, grid, jitter, closed, deferred, stable or '}'.", parser.Token.Token_String);
		}
	}
}

// The next token as a keyword, never a macro call; the float functions seed
// and inside as their own ids.
int Parser::Layout_Session::Next_Keyword()
{
	const int old_ok = parser.Ok_To_Declare;
	parser.Ok_To_Declare = false;
	parser.Get_Token();
	parser.Ok_To_Declare = old_ok;
	const Token_Struct& token = parser.Token;
	if (token.Token_Id == FLOAT_FUNCT_TOKEN && (token.Function_Id == SEED_TOKEN || token.Function_Id == INSIDE_TOKEN))
		return token.Function_Id;
	return token.Token_Id;
}

void Parser::Layout_Session::Once(bool& given, const char *twice)
{
	if (given)
		parser.Error("#layout: %s.", twice);
	given = true;
}

// count, tries: a whole number of at least `minimum`.
long Parser::Layout_Session::Parse_Whole(const char *keyword, double minimum, const char *rule)
{
	const Position keyword_at = Mass_Scene_State::Here(parser);
	const DBL value = parser.Parse_Float();
	if (!(value >= minimum && value < kLargestCount) || value != std::floor(value))
		Mass_Scene_State::Error_At(parser, keyword_at, "#layout: %s must be %s (it is %g).", keyword, rule, value);
	return (long)value;
}

// A distance above 0 that the spatial hash cannot tell from 0 (its square underflows).
static void Refuse_Tiny_Distance(Parser& parser, const Parser::Mass_Scene_State::Position& at, const char *what, DBL d)
{
	if (d > 0.0 && d < massscene::SpatialHash::kLeastDistance)
		Parser::Mass_Scene_State::Error_At(parser, at, "#layout: %s %g is too small to be told from 0 (the least is %g); "
		                                   "write 0 for none.", what, d, massscene::SpatialHash::kLeastDistance);
}

void Parser::Layout_Session::Parse_Min_Distance()
{
	const Position keyword_at = Mass_Scene_State::Here(parser);
	params.min_distance = parser.Parse_Float();
	if (!(params.min_distance >= 0.0))
		Mass_Scene_State::Error_At(parser, keyword_at, "#layout: min_distance must not be negative (it is %g).",
		                           params.min_distance);
	if (!std::isfinite(params.min_distance))
		Mass_Scene_State::Error_At(parser, keyword_at, "#layout: min_distance must be a finite number (it is %g).",
		                           params.min_distance);
	Refuse_Tiny_Distance(parser, keyword_at, "min_distance", params.min_distance);
}

void Parser::Layout_Session::Parse_Stream(bool is_seed)
{
	const Position keyword_at = Mass_Scene_State::Here(parser);
	const DBL value = parser.Parse_Float();
	if (is_seed)
	{
		seed_given = true;
		seed_value = (unsigned int)(int)value;
		uniforms.reset(new PrivateStream(seed_value));
		return;
	}
	stream_given = true;
	const int stream = (int)value;
	if (!(value >= 0.0 && value < (DBL)parser.Number_Of_Random_Generators) || stream != value)
		Mass_Scene_State::Error_At(parser, keyword_at, "#layout: 'stream' needs a random stream made with seed().");
	uniforms.reset(new ParserStream(&parser.next_rand, stream));
}

void Parser::Layout_Session::Parse_Into()
{
	Next_Keyword();
	const Token_Struct& token = parser.Token;
	if (parser.Find_Symbol(0, token.Token_String) != NULL)
		parser.Error("#layout: 'into' needs an identifier for the array of points, not the reserved word '%s'.",
		             token.Token_String);
	if (token.Token_Id == MACRO_ID_TOKEN)
		parser.Error("#layout: 'into %s' names a macro; give the array of points another name.", token.Token_String);
	into = token.Token_String;
}

void Parser::Layout_Session::Parse_Macro()
{
	Next_Keyword();
	const Token_Struct& token = parser.Token;
	if (token.Token_Id != MACRO_ID_TOKEN)
		parser.Error("#layout: '%s' is not a declared macro.", token.Token_String);
	const POV_MACRO *named = reinterpret_cast<POV_MACRO *>(token.Data != NULL ? token.Data : *token.DataPtr);
	macro_at = Mass_Scene_State::Here(parser);
	if (named->Num_Of_Pars > kMaxLayoutMacroParameters)
		parser.Error("#layout: macro '%s' has %d parameters; a layout macro takes at most 5 (Point, Normal, Colour, Index, Accept).",
		             named->Macro_Name, named->Num_Of_Pars);
	macro = Copy_Macro(*named);
	macros_defined_seen = parser.Mass_Scene().macros_defined;
}

// --- Parse_Keywords: section 4 ---------------------------------------------

// density, avoid, rate, direction, grid, jitter, closed; false for any other token.
bool Parser::Layout_Session::Parse_Distribution_Keyword(int keyword)
{
	switch (keyword)
	{
		case DENSITY_TOKEN: Parse_Density(); return true;
		case AVOID_TOKEN: Parse_Avoid(); return true;
		case RATE_TOKEN: Parse_Rate(); return true;
		case DIRECTION_TOKEN: Parse_Direction(); return true;
		case GRID_TOKEN: Parse_Grid(); return true;
		case JITTER_TOKEN: Parse_Jitter(); return true;
		case CLOSED_TOKEN:
			if (closed_given)
				parser.Error("#layout: 'closed' given twice.");
			if (params.placement != massscene::Placement::Along)
				parser.Error("#layout: 'closed' needs 'along SPLINE': it closes a row into a ring.");
			closed_given = params.closed = true;
			return true;
		case ALONG_TOKEN:
			parser.Error("#layout: 'along SPLINE' is a placement: it must come first in the block, instead of "
			             "inside, on_top or on_surface.");
	}
	return false;
}

// density FUNCTION | density PIGMENT
void Parser::Layout_Session::Parse_Density()
{
	if (density)
		parser.Error("#layout: 'density' given twice.");
	const Position density_at = Mass_Scene_State::Here(parser);
	parser.Get_Token();
	const Token_Struct& token = parser.Token;
	FUNCTION_PTR fn = NULL;
	if (token.Token_Id == FUNCTION_TOKEN)
		fn = parser.Parse_Function();
	else if (token.Token_Id == FUNCT_ID_TOKEN)
		fn = parser.Copy_Function(reinterpret_cast<FUNCTION_PTR>(token.Data));
	if (fn != NULL)
	{
		PovFunctionDensity *f = new PovFunctionDensity(parser.sceneData->functionVM, parser.fnVMContext, fn);
		density.reset(f);
		if (f->parameters() > 3)
			Mass_Scene_State::Error_At(parser, density_at, "#layout: the density function takes %u parameters; it "
			                           "gets the point's x, y, z, so it may declare at most 3.", f->parameters());
		return;
	}
	PIGMENT *pigment = NULL;
	if (token.Token_Id == PIGMENT_TOKEN)
	{
		pigment = Create_Pigment();
		parser.Parse_Begin();
		parser.Parse_Pigment(&pigment);
		parser.Parse_End();
	}
	else if (token.Token_Id == PIGMENT_ID_TOKEN)
		pigment = Copy_Pigment(reinterpret_cast<PIGMENT *>(token.Data));
	else
		parser.Error("#layout: 'density' needs a float function (function { ... } or a declared function) or a "
		             "pigment (pigment { ... } or a declared pigment), not '%s'.", token.Token_String);
	Post_Pigment(pigment);
	density.reset(new PovPigmentDensity(pigment, parser.GetParserDataPtr()));
	// Read once here, so a pigment that needs a surface fails where it was written.
	try
	{
		density->at(massscene::Vec3(0, 0, 0));
	}
	catch (const pov_base::Exception& e)
	{
		Mass_Scene_State::Error_At(parser, density_at, "#layout: the density pigment cannot be read as a density (%s); "
		                           "a density reads its pigment as a pigment function does, without a surface, so "
		                           "no uv_mapping.", e.what());
	}
}

// avoid POINTS distance D | avoid OBJECT
void Parser::Layout_Session::Parse_Avoid()
{
	// An array identifier's own position is the token after it (the tokenizer looks for '['): report at 'avoid'.
	const Position avoid_at = Mass_Scene_State::Here(parser);
	parser.Get_Token();
	if (parser.Token.Token_Id == ARRAY_ID_TOKEN)
	{
		Parse_Avoid_Points(avoid_at);
		return;
	}
	parser.Unget_Token();
	ObjectPtr avoided = parser.Parse_Object();
	if (avoided == NULL)
	{
		parser.Get_Token();
		parser.Error("#layout: 'avoid' needs an array of points (then 'distance D') or an object, not '%s'.",
		             parser.Token.Token_String);
	}
	regions.push_back(std::unique_ptr<PovRegion>(new PovRegion(avoided, parser.GetParserDataPtr())));
	avoid.add_region(*regions.back());
}

void Parser::Layout_Session::Parse_Avoid_Points(const Position& avoid_at)
{
	const POV_ARRAY *array = reinterpret_cast<POV_ARRAY *>(*parser.Token.DataPtr);
	if (array->Dims != 0)
		Mass_Scene_State::Error_At(parser, avoid_at, "#layout: 'avoid' needs a one-dimensional array of vectors; this "
		                           "one has %d dimensions.", array->Dims + 1);
	std::vector<massscene::Vec3> points;
	for (int i = 0; i < array->Sizes[0]; ++i)
	{
		if (array->DataPtrs[i] == NULL)
			Mass_Scene_State::Error_At(parser, avoid_at, "#layout: element %d of the 'avoid' array is uninitialized.", i);
		if (array->Type != VECTOR_ID_TOKEN)
			Mass_Scene_State::Error_At(parser, avoid_at, "#layout: 'avoid' needs an array of vectors (3-D points); "
			                           "element %d is not a vector.", i);
		const DBL *v = reinterpret_cast<const DBL *>(array->DataPtrs[i]);
		points.push_back(massscene::Vec3(v[X], v[Y], v[Z]));
	}
	parser.Get_Token();
	if (parser.Token.Token_Id != DISTANCE_TOKEN)
		Mass_Scene_State::Error_At(parser, avoid_at, "#layout: 'avoid POINTS' needs 'distance D' after the array.");
	const Position distance_at = Mass_Scene_State::Here(parser);
	const DBL d = parser.Parse_Float();
	if (!(d >= 0.0) || !std::isfinite(d))
		Mass_Scene_State::Error_At(parser, distance_at, "#layout: the avoid distance must be a finite number >= 0 "
		                           "(it is %g).", d);
	Refuse_Tiny_Distance(parser, distance_at, "the avoid distance", d);
	Engine([&]() { avoid.add_points(points, d); });
}

void Parser::Layout_Session::Parse_Rate()
{
	if (rate_given)
		parser.Error("#layout: 'rate' given twice.");
	if (count_given)
		parser.Error("#layout: 'count' and 'rate' exclude each other: give the number of points or the rate.");
	if (tries_given)
		parser.Error("#layout: 'tries' does not apply with 'rate': a rate ends by itself.");
	if (grid_given)
		parser.Error("#layout: 'rate' does not go with 'grid': a grid's spacing gives its number of points.");
	if (params.placement == massscene::Placement::Along)
		parser.Error("#layout: 'rate' does not go with 'along': give 'count N' for the row.");
	if (params.placement == massscene::Placement::SurfaceChord || params.placement == massscene::Placement::SurfaceProbe)
		parser.Error("#layout: 'rate' needs on_surface uniform: '%s' is not uniform over the surface, so a rate per "
		             "unit of area has no meaning.", massscene::placement_name(params.placement));
	rate_given = true;
	rate_at = Mass_Scene_State::Here(parser);
	params.rate = parser.Parse_Float();
	if (!(params.rate > 0.0) || !std::isfinite(params.rate))
		Mass_Scene_State::Error_At(parser, rate_at, "#layout: rate must be a positive number (it is %g).", params.rate);
}

void Parser::Layout_Session::Parse_Direction()
{
	if (direction_given)
		parser.Error("#layout: 'direction' given twice.");
	if (params.placement != massscene::Placement::OnTop)
		parser.Error("#layout: 'direction' needs on_top: it is the direction of on_top's rays.");
	direction_given = true;
	const Position direction_at = Mass_Scene_State::Here(parser);
	VECTOR v;
	parser.Parse_Vector(v);
	params.direction = massscene::Vec3(v[X], v[Y], v[Z]);
	const double len = massscene::length(params.direction);
	if (!(len > 0.0) || !std::isfinite(len))
		Mass_Scene_State::Error_At(parser, direction_at, "#layout: the on_top direction must be a non-zero vector.");
	if (grid_given && !(v[X] == 0.0 && v[Z] == 0.0 && v[Y] < 0.0))
		Mass_Scene_State::Error_At(parser, direction_at, "#layout: an on_top grid casts its rays straight down; "
		                           "'direction' other than -y does not go with 'grid'.");
}

// grid SPACING: a float, or a vector of spacings per axis.
void Parser::Layout_Session::Parse_Grid()
{
	if (grid_given)
		parser.Error("#layout: 'grid' given twice.");
	if (params.placement != massscene::Placement::Inside && params.placement != massscene::Placement::OnTop)
		parser.Error("#layout: 'grid' needs inside or on_top (a lattice of points in the volume, or of rays from "
		             "above), not %s.", massscene::placement_name(params.placement));
	if (rate_given)
		parser.Error("#layout: 'rate' does not go with 'grid': a grid's spacing gives its number of points.");
	if (direction_given && !(params.direction.x == 0.0 && params.direction.z == 0.0 && params.direction.y < 0.0))
		parser.Error("#layout: an on_top grid casts its rays straight down; 'direction' other than -y does not go "
		             "with 'grid'.");
	grid_given = params.grid = true;
	const Position grid_at = Mass_Scene_State::Here(parser);
	VECTOR v;
	parser.Parse_Vector(v);
	params.spacing = massscene::Vec3(v[X], v[Y], v[Z]);
	const bool y_used = params.placement == massscene::Placement::Inside;
	for (int axis = X; axis <= Z; ++axis)
		if ((axis != Y || y_used) && (!(v[axis] > 0.0) || !std::isfinite(v[axis])))
			Mass_Scene_State::Error_At(parser, grid_at, "#layout: the grid spacing must be positive on every axis "
			                           "(it is <%g, %g, %g>).", v[X], v[Y], v[Z]);
}

void Parser::Layout_Session::Parse_Jitter()
{
	if (jitter_given)
		parser.Error("#layout: 'jitter' given twice.");
	jitter_given = true;
	jitter_at = Mass_Scene_State::Here(parser);
	params.jitter = parser.Parse_Float();
	if (!(params.jitter >= 0.0 && params.jitter <= 1.0))
		Mass_Scene_State::Error_At(parser, jitter_at, "#layout: jitter must lie in [0, 1] (it is %g).", params.jitter);
}

// The checks that need the whole block.
void Parser::Layout_Session::Check_Distribution() const
{
	if (jitter_given && !grid_given)
		Mass_Scene_State::Error_At(parser, jitter_at, "#layout: 'jitter' needs 'grid SPACING': it moves lattice points.");
}

// The engine's view of section 4's keywords. Grids and rows end by
// themselves: no `tries` limit unless given; a grid without count places
// every lattice point that passes.
void Parser::Layout_Session::Start_Distribution()
{
	params.density = density.get();
	params.avoid = avoid.empty() ? NULL : &avoid;
	if ((grid_given || params.placement == massscene::Placement::Along) && !tries_given)
		params.tries = massscene::kNoLimit;
	if (grid_given && !count_given)
		params.count = massscene::kNoLimit;
	if (rate_given)
		params.tries = massscene::kNoLimit;
	if (params.placement == massscene::Placement::Along)
	{
		Engine([&]() { arc.reset(new massscene::ArcLength(*spline, spline->keys())); });
		params.along = arc.get();
	}
}

// --- Start ----------------------------------------------------------------

void Parser::Layout_Session::Start()
{
	params.keep_points = !into.empty();
	Start_Distribution();
	Check_Storage();
	if (stable)
		uniforms.reset(new massscene::StableStream(seed_value));
	if (!uniforms)
		uniforms.reset(new PrivateStream(kDefaultLayoutSeed));
	if (params.placement == massscene::Placement::Along)
	{
		Engine([&]() { run.reset(new massscene::LayoutRun(params, *uniforms)); });
		start = last_progress = last_clock_read = std::chrono::steady_clock::now();
		return;
	}
	parser.Post_Process(object, NULL); // textures down to the primitives, as a render would have them
	geometry.reset(new PovGeometry(object, parser.GetParserDataPtr()));
	// An internal switch, not SDL: benchmarks/sparse/ compares the bounding
	// box's proposal with the regions' in one binary.
	const char *proposal = std::getenv("MASSSCENE_PROPOSAL");
	if (proposal != NULL && std::strcmp(proposal, "bounds") == 0)
		params.proposal = massscene::Proposal::Bounds;
	Engine([&]() { run.reset(new massscene::LayoutRun(params, *geometry, *uniforms)); });
	start = last_progress = last_clock_read = std::chrono::steady_clock::now();
}

// deferred needs into and a macro without Accept; stable needs seed.
void Parser::Layout_Session::Check_Section_5() const
{
	if (deferred && into.empty())
		Mass_Scene_State::Error_At(parser, deferred_at, "#layout: 'deferred' needs 'into POINTS': its macro sees the "
		                           "whole set of points through that array.");
	if (deferred && macro->Num_Of_Pars > kMaxDeferredMacroParameters)
		Mass_Scene_State::Error_At(parser, macro_at, "#layout: macro '%s' has %d parameters; a deferred layout's macro "
		                           "takes at most 4 (Point, Normal, Colour, Index): its points are fixed before the "
		                           "macro runs, so there is no Accept.", macro->Macro_Name, macro->Num_Of_Pars);
	if (stable && stream_given)
		Mass_Scene_State::Error_At(parser, stable_at, "#layout: 'stable' needs 'seed S', not 'stream': each candidate's "
		                           "numbers come from a stream made from the seed and the candidate's number.");
	if (stable && !seed_given)
		Mass_Scene_State::Error_At(parser, stable_at, "#layout: 'stable' needs 'seed S': each candidate's numbers come "
		                           "from a stream made from the seed and the candidate's number.");
}

// A count whose points cannot be stored is an error before the run, not a
// std::bad_alloc after minutes of it.
void Parser::Layout_Session::Check_Storage() const
{
	if (rate_given || params.count == massscene::kNoLimit)
		return; // a rate or a grid without count: the number is known only at the end
	const char *kept = (params.keep_points && params.min_distance > 0) ? "'into' and min_distance"
	                 : params.keep_points ? "'into'" : "min_distance";
	if (params.count > massscene::LayoutRun::max_count(params))
		Mass_Scene_State::Error_At(parser, at, "#layout: count %ld is more than the %ld points a layout with min_distance "
		                           "can hold.", params.count, massscene::LayoutRun::max_count(params));
	if (params.keep_points && params.count > INT_MAX)
		Mass_Scene_State::Error_At(parser, at, "#layout: count %ld is more than the %d points an 'into' array can hold.",
		                           params.count, INT_MAX);
	const double per_point = massscene::LayoutRun::storage_per_point(params) + (params.keep_points ? kIntoBytesPerPoint : 0.0);
	const double needed = per_point * (double)params.count, memory = Physical_Memory();
	if (per_point > 0.0 && memory > 0.0 && needed > memory)
		Mass_Scene_State::Error_At(parser, at, "#layout: count %ld needs up to %s to store its points for %s (%.0f bytes "
		                           "per point), more than this machine's %s of memory; lower the count.", params.count,
		                           Bytes_Text(needed).c_str(), kept, per_point, Bytes_Text(memory).c_str());
}

// --- Next_Candidate, Call_Macro, Macro_Returned ---------------------------

bool Parser::Layout_Session::Next_Candidate()
{
	if (pending)
	{
		pending = false;
		Engine([&]() { accepted ? run->accept() : run->reject(); });
	}
	// Failed tries come back in slices, so a layout that keeps failing still
	// answers a cancel (Ctrl-C, SIGTERM) and reports progress.
	massscene::Step step;
	do
	{
		parser.Cooperate(); // throws when the user stops the parse
		Report_Progress();
	} while ((step = Engine([&]() { return run->advance(candidate, kTriesPerSlice); })) == massscene::Step::Busy);
	pending = (step == massscene::Step::Candidate);
	return pending;
}

// The candidate for the next macro call. A deferred layout first places all
// its points (the same pipeline, every candidate accepted), declares `into`,
// then hands out its points in index order. The Index: the number of points
// accepted before, or with `stable` the candidate's number.
bool Parser::Layout_Session::Next_Call()
{
	if (!deferred)
	{
		if (!Next_Candidate())
			return false;
		index = stable ? (DBL)(run->tries_total() - 1) : (DBL)run->found();
		return true;
	}
	if (!placed)
	{
		Place_All();
		Publish_Into();
		placed = true;
	}
	if (next_deferred == deferred_points.size())
		return false;
	const massscene::DeferredPoint& p = deferred_points.at(next_deferred);
	candidate.point = p.point;
	candidate.normal = p.normal;
	colour = p.colour;
	index = stable ? (DBL)deferred_numbers[next_deferred] : (DBL)next_deferred;
	++next_deferred;
	return true;
}

void Parser::Layout_Session::Place_All()
{
	const bool wants_colour = macro->Num_Of_Pars >= 3;
	while (Next_Candidate())
	{
		const massscene::Colour c = !wants_colour || !geometry ? massscene::Colour{1, 1, 1, 0, 0}
		                          : Engine([&]() { return geometry->colour(candidate.point, candidate.part); });
		Engine([&]() { deferred_points.add(candidate.point, candidate.normal, c); });
		deferred_numbers.push_back(run->tries_total() - 1);
		accepted = true; // Next_Candidate accepts it
	}
}

// A progress line every kProgressInterval seconds, found or not.
void Parser::Layout_Session::Report_Progress()
{
	// Reading the clock costs as much as placing a point on a sphere: when
	// calls come less than 1 ms apart, look only at every 32nd.
	if (--calls_until_clock > 0)
		return;
	const std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now();
	calls_until_clock = now - last_clock_read < std::chrono::milliseconds(1) ? 32 : 1;
	last_clock_read = now;
	if (std::chrono::duration<double>(now - last_progress).count() < kProgressInterval)
		return;
	last_progress = now;
	if (rate_given || params.count == massscene::kNoLimit)
		parser.Debug_Info("#layout at line %d: %ld points so far (%ld tries, %.1f s)\n", (int)at.line,
		                  run->found(), run->tries_total(), Seconds_Since(start));
	else
		parser.Debug_Info("#layout at line %d: %ld of %ld points so far (%ld tries, %.1f s)\n", (int)at.line,
		                  run->found(), params.count, run->tries_total(), Seconds_Since(start));
}

void Parser::Layout_Session::Call_Macro()
{
	// Enter_Macro's own limits, checked before the arguments are made (it would not free them).
	if (parser.Table_Index + 1 >= MAX_NUMBER_OF_TABLES || parser.CS_Index + 1 >= COND_STACK_SIZE)
		Mass_Scene_State::Error_At(parser, at, "#layout: layouts and macros nested too deep (%d levels); does the macro "
		                           "'%s' run a #layout that calls it again without end?", parser.CS_Index, macro->Macro_Name);
	SYM_ENTRY **arguments = NULL;
	if (macro->Num_Of_Pars > 0)
		arguments = reinterpret_cast<SYM_ENTRY **>(POV_MALLOC(sizeof(SYM_ENTRY *) * macro->Num_Of_Pars, "parameters"));
	for (int i = 0; i < macro->Num_Of_Pars; ++i)
		arguments[i] = Argument(i);
	parser.Enter_Macro(macro, arguments);
}

// Point, Normal, Colour, Index, Accept: the macro's parameter i.
SYM_ENTRY *Parser::Layout_Session::Argument(int i)
{
	const char *name = macro->Par_Name[i];
	if (i == 0 || i == 1)
	{
		const massscene::Vec3& v = (i == 0) ? candidate.point : candidate.normal;
		VECTOR *vector = Create_Vector();
		(*vector)[X] = v.x; (*vector)[Y] = v.y; (*vector)[Z] = v.z;
		SYM_ENTRY *entry = parser.Create_Entry(1, name, VECTOR_ID_TOKEN);
		entry->Data = vector;
		return entry;
	}
	if (i == 2)
	{
		// A row has no object: white.
		const massscene::Colour rgbft = deferred ? colour : !geometry ? massscene::Colour{1, 1, 1, 0, 0}
		                              : Engine([&]() { return geometry->colour(candidate.point, candidate.part); });
		COLOUR *colour = Create_Colour();
		(*colour)[pRED] = rgbft.r; (*colour)[pGREEN] = rgbft.g; (*colour)[pBLUE] = rgbft.b;
		(*colour)[pFILTER] = rgbft.f; (*colour)[pTRANSM] = rgbft.t;
		SYM_ENTRY *entry = parser.Create_Entry(1, name, COLOUR_ID_TOKEN);
		entry->Data = colour;
		return entry;
	}
	DBL *value = Create_Float();
	*value = (i == 3) ? index : 1.0;
	SYM_ENTRY *entry = parser.Create_Entry(1, name, FLOAT_ID_TOKEN);
	entry->Data = value;
	return entry;
}

void Parser::Layout_Session::Macro_Returned()
{
	Warn_If_Macro_Redefined();
	accepted = true;
	if (macro->Num_Of_Pars < kMaxLayoutMacroParameters)
		return;
	const char *name = macro->Par_Name[kMaxLayoutMacroParameters - 1];
	SYM_ENTRY *accept = parser.Find_Symbol(parser.Table_Index, name);
	if (accept == NULL || accept->Token_Number != FLOAT_ID_TOKEN || accept->Data == NULL)
		Mass_Scene_State::Error_At(parser, at, "#layout: the macro's Accept parameter '%s' must hold true or false when "
		                           "the macro ends.", name);
	accepted = fabs(*reinterpret_cast<DBL *>(accept->Data)) > EPSILON;
}

// The macro redefined its own name: say that the layout keeps its first definition.
void Parser::Layout_Session::Warn_If_Macro_Redefined()
{
	if (warned_redefined)
		return;
	// Only a #macro can redefine it: none parsed since the last look, nothing to see.
	const unsigned long defined = parser.Mass_Scene().macros_defined;
	if (defined == macros_defined_seen)
		return;
	macros_defined_seen = defined;
	SYM_ENTRY *entry = NULL;
	if (macro_name_hash < 0)
		macro_name_hash = parser.get_hash_value(macro->Macro_Name);
	for (int table = parser.Table_Index; table > 0 && entry == NULL; --table)
		entry = parser.Find_Symbol_Hashed(table, macro->Macro_Name, macro_name_hash);
	if (entry == NULL || entry->Token_Number != MACRO_ID_TOKEN || entry->Data == NULL)
		return; // #undef, or now another kind of identifier: the running macro goes on, as in stock
	const POV_MACRO& named = *reinterpret_cast<const POV_MACRO *>(entry->Data);
	if (named.Macro_File_Pos.offset == macro->Macro_File_Pos.offset && named.Macro_Filename != NULL &&
	    macro->Macro_Filename != NULL && parser.UCS2_strcmp(named.Macro_Filename, macro->Macro_Filename) == 0)
		return;
	warned_redefined = true;
	Mass_Scene_State::Warning_At(parser, at, "#layout: macro '%s' was redefined while the layout ran (now %d parameters, "
	                             "was %d); the layout goes on calling it as it was when #layout named it.",
	                             macro->Macro_Name, named.Num_Of_Pars, macro->Num_Of_Pars);
}

// --- Report, Publish_Into -------------------------------------------------

// Adds this run to its #layout's totals; returns how many runs it has had.
long Parser::Layout_Session::Add_To_Totals()
{
	const bool unlimited = rate_given || params.count == massscene::kNoLimit;
	Mass_Scene_State::Layout_Totals& totals = parser.Mass_Scene().layout_totals[std::make_pair(at.file, at.line)];
	totals.placement = std::string(massscene::placement_name(params.placement)) + (grid_given ? " grid" : "");
	totals.line = at.line;
	totals.found += run->found();
	totals.wanted += unlimited ? 0 : params.count;
	totals.unlimited = totals.unlimited || unlimited;
	totals.tries += run->tries_total();
	totals.seconds += Seconds_Since(start);
	return ++totals.runs;
}

void Parser::Layout_Session::Report_Line()
{
	const char *kind = grid_given ? " grid" : "";
	if (rate_given)
		parser.Debug_Info("#layout at line %d: %s placed %ld points at rate %g in %ld tries, %.3f s\n", (int)at.line,
		                  massscene::placement_name(params.placement), run->found(), params.rate, run->tries_total(),
		                  Seconds_Since(start));
	else if (params.count == massscene::kNoLimit)
		parser.Debug_Info("#layout at line %d: %s%s placed %ld points in %ld tries, %.3f s\n", (int)at.line,
		                  massscene::placement_name(params.placement), kind, run->found(), run->tries_total(),
		                  Seconds_Since(start));
	else
		parser.Debug_Info("#layout at line %d: %s%s placed %ld of %ld points in %ld tries, %.3f s\n", (int)at.line,
		                  massscene::placement_name(params.placement), kind, run->found(), params.count,
		                  run->tries_total(), Seconds_Since(start));
}

void Parser::Layout_Session::Report()
{
	// A run again of the same #layout is left to the summary at the end of the parse, unless +V.
	if (Add_To_Totals() == 1 || parser.sceneData->verbose)
		Report_Line();
	if (run->bound_violations() > 0)
		Mass_Scene_State::Warning_At(parser, at, "#layout at line %d: %ld lines met a part of the object more often "
		                             "than its shape allows (a rounding case); the bound was raised, and the points "
		                             "before may be slightly uneven.", (int)at.line, run->bound_violations());
	if (!run->stopped_early())
		return;
	const bool no_inside = params.placement == massscene::Placement::Inside && Find_Part_Without_Inside(object) != NULL;
	Mass_Scene_State::Warning_At(parser, at, "#layout at line %d: gave up after %ld unsuccessful tries in a row; found "
	                             "%ld of %ld points%s", (int)at.line, params.tries, run->found(), params.count,
	                             no_inside ? "; the object is, or has a part that is, a surface without an inside (a "
	                                         "mesh without inside_vector, a triangle, a bicubic_patch, ...), where "
	                                         "'inside' never finds a point: give a closed mesh an inside_vector." : ".");
}

// As #declare: replace the identifier where it is visible, else make it global.
void Parser::Layout_Session::Publish_Into()
{
	if (into.empty() || published)
		return;
	published = true;
	const std::vector<massscene::Vec3>& points = run->points();
	const int n = (int)points.size();
	POV_ARRAY *array = reinterpret_cast<POV_ARRAY *>(POV_MALLOC(sizeof(POV_ARRAY), "array"));
	array->Dims = 0;
	array->Type = VECTOR_ID_TOKEN;
	array->Total = n;
	array->Sizes[0] = n;
	array->Mags[0] = 1;
	array->DataPtrs = (n > 0) ? reinterpret_cast<void **>(POV_MALLOC(sizeof(void *) * n, "array")) : NULL;
	for (int i = 0; i < n; ++i)
	{
		VECTOR *vector = Create_Vector();
		(*vector)[X] = points[i].x; (*vector)[Y] = points[i].y; (*vector)[Z] = points[i].z;
		array->DataPtrs[i] = vector;
	}
	SYM_ENTRY *entry = NULL;
	for (int table = parser.Table_Index; table > 0 && entry == NULL; --table)
		entry = parser.Find_Symbol(table, into.c_str());
	if (entry != NULL)
		parser.Destroy_Ident_Data(entry->Data, entry->Token_Number);
	else
		entry = parser.Add_Symbol(1, into.c_str(), ARRAY_ID_TOKEN);
	entry->Token_Number = ARRAY_ID_TOKEN;
	entry->Data = array;
	parser.Mass_Scene_Arrays_Changed();
}

// --- The hooks upstream calls (patch 0005) ---------------------------------

void Parser::Parse_Layout()
{
	std::unique_ptr<Layout_Session> session(new Layout_Session(*this));
	session->Parse_Placement();
	session->Parse_Keywords();
	session->Start();
	Inc_CS_Index();
	Cond_Stack[CS_Index].Cond_Type = LAYOUT_COND;
	Cond_Stack[CS_Index].Layout = Mass_Scene_State::Own(Mass_Scene().layouts, session.release());
	Resume_Layout();
}

// Return_From_Macro, before the macro's locals go.
void Parser::Layout_Macro_Returning()
{
	Cond_Stack[CS_Index - 1].Layout->Macro_Returned();
}

// Back on LAYOUT_COND: the macro returned, or the layout just started.
void Parser::Resume_Layout()
{
	Layout_Session *session = Cond_Stack[CS_Index].Layout;
	if (session->Next_Call())
	{
		session->Call_Macro();
		return;
	}
	session->Report();
	session->Publish_Into();
	Mass_Scene_State::Release(Mass_Scene().layouts, session);
	Cond_Stack[CS_Index].Layout = NULL;
	--CS_Index;
}

// One line for each #layout that ran more than once (Parser::Run, after a parse without error).
void Parser::Mass_Scene_Parse_Done()
{
	if (Mass_Scene_Data == NULL)
		return;
	for (const auto& site : Mass_Scene_Data->layout_totals)
	{
		const Mass_Scene_State::Layout_Totals& t = site.second;
		if (t.runs < 2)
			continue;
		if (t.unlimited)
			Debug_Info("#layout at line %d: %s ran %ld times, placed %ld points in %ld tries, %.3f s in all\n",
			           (int)t.line, t.placement.c_str(), t.runs, t.found, t.tries, t.seconds);
		else
			Debug_Info("#layout at line %d: %s ran %ld times, placed %ld of %ld points in %ld tries, %.3f s in all\n",
			           (int)t.line, t.placement.c_str(), t.runs, t.found, t.wanted, t.tries, t.seconds);
	}
}

}
