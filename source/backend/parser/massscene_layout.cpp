// #layout { PLACEMENT count N ... macro MACRO_NAME }: parser glue.
//
// Parse_Layout gathers the block into massscene::LayoutParams and starts a
// massscene::LayoutRun on the object (through PovGeometry). The layout then
// lives on Cond_Stack as LAYOUT_COND: each candidate point becomes a call of
// the author's macro, whose output goes wherever #layout stands; when the
// macro returns, Resume_Layout accepts or rejects the point and calls the
// macro again, until the run ends.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/parser/massscene_glue.h"

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "backend/colour/colour.h"
#include "backend/math/matrices.h"
#include "backend/massscene/pov_geometry.h"
#include "backend/scene/objects.h"
#include "backend/shape/mesh.h"
#include "backend/support/randomsequences.h"
#include "massscene/layout_run.h"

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
// An `into` array's element: its pointer and the VECTOR it points to
// (24 bytes, 32 with the allocator's header).
const double kIntoBytesPerPoint = sizeof(void *) + 32.0;
const int kMaxLayoutMacroParameters = 5; // Point, Normal, Colour, Index, Accept
const double kLargestCount = 9.0e18; // below LONG_MAX: count and tries convert exactly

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

const char *Placement_Name(const massscene::LayoutParams& params)
{
	switch (params.placement)
	{
		case massscene::Placement::Inside: return "inside";
		case massscene::Placement::OnTop:  return "on_top";
		default: break;
	}
	switch (params.method)
	{
		case massscene::SurfaceMethod::Chord: return "on_surface chord";
		case massscene::SurfaceMethod::Probe: return "on_surface probe";
		default: return "on_surface uniform";
	}
}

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
}

class Parser::Layout_Session
{
	public:
		// Where a piece of the block was written: messages name this file and
		// line, not the token the parser happens to hold (a parsed value's
		// look-ahead, or the end of the macro the layout last called).
		struct Position
		{
			UCS2String file;
			POV_LONG line = 0;
			POV_LONG column = 0;
			POV_LONG offset = 0;
		};

		// The position of the parser's current token.
		static Position Here(const Parser& parser)
		{
			Position at;
			if (parser.Token.FileHandle != NULL)
			{
				at.file = parser.Token.FileHandle->name();
				at.line = parser.Token.Token_File_Pos.lineno;
				at.column = parser.Token.Token_Col_No;
				at.offset = parser.Token.Token_File_Pos.offset;
			}
			return at;
		}

		// A parse error at a given position; does not return.
		static void Error_At(Parser& parser, const Position& at, const char *format, ...)
		{
			va_list arguments;
			va_start(arguments, format);
			const std::string text = Format(format, arguments);
			va_end(arguments);
			if (at.line > 0)
				parser.messageFactory.ErrorAt(POV_EXCEPTION(kParseErr, text.c_str()), at.file.c_str(), at.line,
				                              at.column, at.offset, "%s", text.c_str());
			parser.Error("%s", text.c_str()); // ErrorAt throws; this only without a position
		}

		static void Warning_At(Parser& parser, const Position& at, const char *format, ...)
		{
			va_list arguments;
			va_start(arguments, format);
			const std::string text = Format(format, arguments);
			va_end(arguments);
			if (at.line > 0)
				parser.messageFactory.WarningAt(0, at.file.c_str(), at.line, at.column, at.offset, "%s", text.c_str());
			else
				parser.Warning(0, "%s", text.c_str());
		}

	private:
		static std::string Format(const char *format, va_list arguments)
		{
			char buffer[1024];
			vsnprintf(buffer, sizeof(buffer), format, arguments);
			return buffer;
		}

	public:

		~Layout_Session()
		{
			if (object != NULL)
				Destroy_Object(object);
			Free_Macro(macro);
		}

		// The layout calls the macro as it was when #layout named it: its own
		// copy, so an #undef or a redefinition inside the macro changes later
		// uses of the name, not this layout (as a running macro keeps running).
		static POV_MACRO *Copy_Macro(const POV_MACRO& original)
		{
			POV_MACRO *copy = reinterpret_cast<POV_MACRO *>(POV_MALLOC(sizeof(POV_MACRO), "macro"));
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

		static void Free_Macro(POV_MACRO *macro)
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

		void Warn_If_Macro_Redefined(Parser& parser);
		void Check_Storage(Parser& parser) const;
		void Report_Progress(Parser& parser);

		massscene::LayoutParams params;
		ObjectPtr object = NULL; // our post-processed copy
		std::unique_ptr<PovGeometry> geometry;
		std::unique_ptr<massscene::UniformSource> uniforms;
		std::unique_ptr<massscene::LayoutRun> run;
		POV_MACRO *macro = NULL;
		std::string into;
		Position at;   // the #layout directive
		POV_LONG line = 0;
		massscene::Candidate candidate;
		bool pending = false;  // the macro has the candidate
		bool warned_redefined = false;
		bool accepted = true;
		std::chrono::steady_clock::time_point start, last_progress;
};

// The macro redefined its own name: say that the layout keeps its first definition.
void Parser::Mass_Scene_State::Free_Layout::operator()(Layout_Session *session) const
{
	delete session;
}

void Parser::Layout_Session::Warn_If_Macro_Redefined(Parser& parser)
{
	if (warned_redefined)
		return;
	const POV_MACRO& ours = *macro;
	SYM_ENTRY *entry = NULL;
	for (int table = parser.Table_Index; table > 0 && entry == NULL; --table)
		entry = parser.Find_Symbol(table, ours.Macro_Name);
	if (entry == NULL || entry->Token_Number != MACRO_ID_TOKEN || entry->Data == NULL)
		return; // #undef, or now another kind of identifier: the running macro goes on, as in stock
	const POV_MACRO& named = *reinterpret_cast<const POV_MACRO *>(entry->Data);
	if (named.Macro_File_Pos.offset == ours.Macro_File_Pos.offset && named.Macro_Filename != NULL &&
	    ours.Macro_Filename != NULL && parser.UCS2_strcmp(named.Macro_Filename, ours.Macro_Filename) == 0)
		return;
	warned_redefined = true;
	Warning_At(parser, at,
	                           "#layout: macro '%s' was redefined while the layout ran (now %d parameters, was %d); "
	                           "the layout goes on calling it as it was when #layout named it.",
	                           ours.Macro_Name, named.Num_Of_Pars, ours.Num_Of_Pars);
}

// A count whose points cannot be stored is an error before the run, not a
// std::bad_alloc after minutes of it.
void Parser::Layout_Session::Check_Storage(Parser& parser) const
{
	const char *kept = (params.keep_points && params.min_distance > 0) ? "'into' and min_distance"
	                 : params.keep_points ? "'into'" : "min_distance";
	if (params.count > massscene::LayoutRun::max_count(params))
		Error_At(parser, at, "#layout: count %ld is more than the %ld points a layout with min_distance can hold.",
		         params.count, massscene::LayoutRun::max_count(params));
	if (params.keep_points && params.count > INT_MAX)
		Error_At(parser, at, "#layout: count %ld is more than the %d points an 'into' array can hold.",
		         params.count, INT_MAX);
	const double per_point = massscene::LayoutRun::storage_per_point(params) + (params.keep_points ? kIntoBytesPerPoint : 0.0);
	const double needed = per_point * (double)params.count, memory = Physical_Memory();
	if (per_point > 0.0 && memory > 0.0 && needed > memory)
		Error_At(parser, at, "#layout: count %ld needs up to %s to store its points for %s (%.0f bytes per point), "
		         "more than this machine's %s of memory; lower the count.",
		         params.count, Bytes_Text(needed).c_str(), kept, per_point, Bytes_Text(memory).c_str());
}

// A progress line every kProgressInterval seconds, found or not.
void Parser::Layout_Session::Report_Progress(Parser& parser)
{
	if (Seconds_Since(last_progress) < kProgressInterval)
		return;
	last_progress = std::chrono::steady_clock::now();
	parser.Debug_Info("#layout at line %d: %ld of %ld points so far (%ld tries, %.1f s)\n", (int)line,
	                  run->found(), params.count, run->tries_total(), Seconds_Since(start));
}

void Parser::Parse_Layout()
{
	std::unique_ptr<Layout_Session> session(new Layout_Session);
	massscene::LayoutParams& params = session->params;
	session->at = Layout_Session::Here(*this);
	session->line = session->at.line > 0 ? session->at.line : Input_File->In_File->line();

	GET(LEFT_CURLY_TOKEN);

	Get_Token();
	const Layout_Session::Position placement_at = Layout_Session::Here(*this);
	if (Token.Token_Id == FLOAT_FUNCT_TOKEN && Token.Function_Id == INSIDE_TOKEN)
		params.placement = massscene::Placement::Inside;
	else if (Token.Token_Id == ON_TOP_TOKEN)
		params.placement = massscene::Placement::OnTop;
	else if (Token.Token_Id == ON_SURFACE_TOKEN)
		params.placement = massscene::Placement::OnSurface;
	else
		Error("#layout: the block must start with a placement: inside, on_top or on_surface, then the object.");

	session->object = Parse_Object();
	if (session->object == NULL)
	{
		Get_Token();
		if (Token.Token_Id == IDENTIFIER_TOKEN)
			Error("#layout: '%s' is undeclared; the placement needs an object (an object identifier or an object statement).",
			      Token.Token_String);
		Error("#layout: expected an object (an identifier or an object statement) after the placement, not '%s'.",
		      Token.Token_String);
	}
	if (Is_Unbounded(session->object))
		Layout_Session::Error_At(*this, placement_at,
		                         "#layout: the object is unbounded (infinite, e.g. a plane); clip it or bound it, "
		                         "e.g. intersect it with a box.");
	if (params.placement == massscene::Placement::Inside && Has_Unbounded_Solid(session->object))
		Layout_Session::Error_At(*this, placement_at,
		                         "#layout: the object's inside is unbounded (an inverse object, or a union with one); "
		                         "'inside' needs a bounded solid: intersect it with a box.");
	if (params.placement == massscene::Placement::OnSurface &&
	    dynamic_cast<const Mesh *>(Find_Part_Without_Inside(session->object)) != NULL)
		Layout_Session::Warning_At(*this, placement_at,
		                           "#layout: on_surface of a mesh without inside_vector: POV-Ray cannot tell its inside, "
		                           "so each Normal faces the side its ray came from, inward as often as not; give a closed "
		                           "mesh an inside_vector for outward normals.");

	if (params.placement == massscene::Placement::OnSurface)
	{
		Get_Token();
		switch (Token.Token_Id)
		{
			case UNIFORM_TOKEN: params.method = massscene::SurfaceMethod::Uniform; break;
			case CHORD_TOKEN:   params.method = massscene::SurfaceMethod::Chord;   break;
			case PROBE_TOKEN:
			{
				params.method = massscene::SurfaceMethod::Probe;
				const Layout_Session::Position probe_at = Layout_Session::Here(*this);
				Get_Token();
				switch (Token.Token_Id)
				{
					case COUNT_TOKEN: case MIN_DISTANCE_TOKEN: case TRIES_TOKEN: case STREAM_TOKEN:
					case INTO_TOKEN: case MACRO_TOKEN: case RIGHT_CURLY_TOKEN:
						UNGET
						break;
					default:
						if (Token.Token_Id == FLOAT_FUNCT_TOKEN && Token.Function_Id == SEED_TOKEN)
						{
							UNGET
							break;
						}
						UNGET
						params.probe_radius = Parse_Float();
						if (params.probe_radius <= 0.0)
							Layout_Session::Error_At(*this, probe_at,
							                         "#layout: the probe RADIUS must be positive (it is %g).",
							                         params.probe_radius);
						break;
				}
				break;
			}
			case IDENTIFIER_TOKEN:
				Error("#layout: unexpected '%s' after 'on_surface OBJECT'; expected a method (uniform, chord or probe) "
				      "or count, min_distance, tries, seed, stream, into, macro.", Token.Token_String);
				break;
			default:
				UNGET
				break;
		}
	}

	bool have_count = false, have_min_distance = false, have_tries = false, have_stream = false;
	bool have_into = false, have_macro = false;
	bool done = false;
	while (!done)
	{
		const int old_ok = Ok_To_Declare;
		Ok_To_Declare = false; // a keyword, never a macro call
		Get_Token();
		Ok_To_Declare = old_ok;
		const Layout_Session::Position keyword_at = Layout_Session::Here(*this);

		const bool is_seed = (Token.Token_Id == FLOAT_FUNCT_TOKEN && Token.Function_Id == SEED_TOKEN);
		if (is_seed || Token.Token_Id == STREAM_TOKEN)
		{
			if (have_stream)
				Error("#layout: give 'seed' or 'stream' once.");
			have_stream = true;
			const DBL value = Parse_Float();
			if (is_seed)
				session->uniforms.reset(new PrivateStream((unsigned int)(int)value));
			else
			{
				const int stream = (int)value;
				if (value < 0.0 || stream != value || stream >= (int)Number_Of_Random_Generators)
					Layout_Session::Error_At(*this, keyword_at, "#layout: 'stream' needs a random stream made with seed().");
				session->uniforms.reset(new ParserStream(&next_rand, stream));
			}
			continue;
		}

		switch (Token.Token_Id)
		{
			case COUNT_TOKEN:
			{
				if (have_count)
					Error("#layout: 'count' given twice.");
				have_count = true;
				const DBL value = Parse_Float();
				if (!(value >= 0.0 && value < kLargestCount) || value != std::floor(value))
					Layout_Session::Error_At(*this, keyword_at, "#layout: count must be a non-negative integer (it is %g).", value);
				params.count = (long)value;
				break;
			}
			case MIN_DISTANCE_TOKEN:
				if (have_min_distance)
					Error("#layout: 'min_distance' given twice.");
				have_min_distance = true;
				params.min_distance = Parse_Float();
				if (!(params.min_distance >= 0.0))
					Layout_Session::Error_At(*this, keyword_at, "#layout: min_distance must not be negative (it is %g).",
					                         params.min_distance);
				if (!std::isfinite(params.min_distance))
					Layout_Session::Error_At(*this, keyword_at, "#layout: min_distance must be a finite number (it is %g).",
					                         params.min_distance);
				break;
			case TRIES_TOKEN:
			{
				if (have_tries)
					Error("#layout: 'tries' given twice.");
				have_tries = true;
				const DBL value = Parse_Float();
				if (!(value >= 1.0 && value < kLargestCount) || value != std::floor(value))
					Layout_Session::Error_At(*this, keyword_at, "#layout: tries must be an integer of at least 1 (it is %g).",
					                         value);
				params.tries = (long)value;
				break;
			}
			case INTO_TOKEN:
				if (have_into)
					Error("#layout: 'into' given twice.");
				have_into = true;
				Ok_To_Declare = false;
				Get_Token();
				Ok_To_Declare = old_ok;
				if (Find_Symbol(0, Token.Token_String) != NULL)
					Error("#layout: 'into' needs an identifier for the array of points, not the reserved word '%s'.", Token.Token_String);
				if (Token.Token_Id == MACRO_ID_TOKEN)
					Error("#layout: 'into %s' names a macro; give the array of points another name.", Token.Token_String);
				session->into = Token.Token_String;
				break;
			case MACRO_TOKEN:
				if (have_macro)
					Error("#layout: 'macro' given twice.");
				have_macro = true;
				Ok_To_Declare = false;
				Get_Token();
				Ok_To_Declare = old_ok;
				if (Token.Token_Id != MACRO_ID_TOKEN)
					Error("#layout: '%s' is not a declared macro.", Token.Token_String);
			{
				const POV_MACRO *named = reinterpret_cast<POV_MACRO *>(Token.Data != NULL ? Token.Data : *Token.DataPtr);
				if (named->Num_Of_Pars > kMaxLayoutMacroParameters)
					Error("#layout: macro '%s' has %d parameters; a layout macro takes at most 5 (Point, Normal, Colour, Index, Accept).",
					      named->Macro_Name, named->Num_Of_Pars);
				session->macro = Layout_Session::Copy_Macro(*named);
				break;
			}
			case RIGHT_CURLY_TOKEN:
				done = true;
				break;
			case END_OF_FILE_TOKEN:
				Error("#layout: the end of the file came before the '}' closing the block.");
				break;
			case ON_TOP_TOKEN:
			case ON_SURFACE_TOKEN:
				Error("#layout: only one placement per layout.");
				break;
			case UNIFORM_TOKEN:
			case CHORD_TOKEN:
			case PROBE_TOKEN:
				Error("#layout: '%s' must follow 'on_surface OBJECT' directly.", Token.Token_String);
				break;
			default:
				if (Token.Token_Id == FLOAT_FUNCT_TOKEN && Token.Function_Id == INSIDE_TOKEN)
					Error("#layout: only one placement per layout.");
				Error("#layout: unexpected '%s'; expected count, min_distance, tries, seed, stream, into, macro or '}'.",
				      Token.Token_String);
		}
	}

	if (!have_count)
		Error("#layout: 'count N' is missing.");
	if (!have_macro)
		Error("#layout: 'macro MACRO_NAME' is missing.");
	params.keep_points = !session->into.empty();
	session->Check_Storage(*this);
	Post_Process(session->object, NULL); // textures down to the primitives, as a render would have them
	session->geometry.reset(new PovGeometry(session->object, GetParserDataPtr()));
	if (!session->uniforms)
		session->uniforms.reset(new PrivateStream(kDefaultLayoutSeed));
	try
	{
		session->run.reset(new massscene::LayoutRun(params, *session->geometry, *session->uniforms));
	}
	catch (const std::invalid_argument& e)
	{
		Layout_Session::Error_At(*this, session->at, "#layout: %s", e.what());
	}
	session->start = session->last_progress = std::chrono::steady_clock::now();

	Inc_CS_Index();
	Cond_Stack[CS_Index].Cond_Type = LAYOUT_COND;
	Cond_Stack[CS_Index].Layout = Mass_Scene_State::Own(Mass_Scene().layouts, session.release());
	Resume_Layout();
}

void Parser::Layout_Macro_Returning()
{
	Layout_Session& session = *Cond_Stack[CS_Index - 1].Layout;
	const POV_MACRO *macro = Cond_Stack[CS_Index].PMac;
	session.Warn_If_Macro_Redefined(*this);
	session.accepted = true;
	if (macro->Num_Of_Pars < kMaxLayoutMacroParameters)
		return;
	const char *name = macro->Par_Name[kMaxLayoutMacroParameters - 1];
	SYM_ENTRY *accept = Find_Symbol(Table_Index, name);
	if (accept == NULL || accept->Token_Number != FLOAT_ID_TOKEN || accept->Data == NULL)
		Layout_Session::Error_At(*this, session.at,
		                         "#layout: the macro's Accept parameter '%s' must hold true or false when the macro ends.",
		                         name);
	session.accepted = fabs(*reinterpret_cast<DBL *>(accept->Data)) > EPSILON;
}

void Parser::Resume_Layout()
{
	Layout_Session *session = Cond_Stack[CS_Index].Layout;
	massscene::LayoutRun& run = *session->run;

	if (session->pending)
	{
		session->pending = false;
		if (session->accepted)
			run.accept();
		else
			run.reject();
	}

	// Failed tries come back in slices, so a layout that keeps failing still
	// answers a cancel (Ctrl-C, SIGTERM) and reports progress.
	massscene::Step step;
	do
	{
		Cooperate(); // throws when the user stops the parse
		session->Report_Progress(*this);
	} while ((step = run.advance(session->candidate, kTriesPerSlice)) == massscene::Step::Busy);

	if (step == massscene::Step::Candidate)
	{
		session->pending = true;
		const massscene::Candidate& c = session->candidate;
		POV_MACRO *macro = session->macro;
		SYM_ENTRY **arguments = NULL;
		if (macro->Num_Of_Pars > 0)
			arguments = reinterpret_cast<SYM_ENTRY **>(POV_MALLOC(sizeof(SYM_ENTRY *) * macro->Num_Of_Pars, "parameters"));
		for (int i = 0; i < macro->Num_Of_Pars; ++i)
		{
			switch (i)
			{
				case 0:
				case 1:
				{
					const massscene::Vec3& v = (i == 0) ? c.point : c.normal;
					VECTOR *vector = Create_Vector();
					(*vector)[X] = v.x; (*vector)[Y] = v.y; (*vector)[Z] = v.z;
					arguments[i] = Create_Entry(1, macro->Par_Name[i], VECTOR_ID_TOKEN);
					arguments[i]->Data = vector;
					break;
				}
				case 2:
				{
					const massscene::Colour rgbft = session->geometry->colour(c.point, c.part);
					COLOUR *colour = Create_Colour();
					(*colour)[pRED] = rgbft.r; (*colour)[pGREEN] = rgbft.g; (*colour)[pBLUE] = rgbft.b;
					(*colour)[pFILTER] = rgbft.f; (*colour)[pTRANSM] = rgbft.t;
					arguments[i] = Create_Entry(1, macro->Par_Name[i], COLOUR_ID_TOKEN);
					arguments[i]->Data = colour;
					break;
				}
				default:
				{
					DBL *value = Create_Float();
					*value = (i == 3) ? (DBL)run.found() : 1.0;
					arguments[i] = Create_Entry(1, macro->Par_Name[i], FLOAT_ID_TOKEN);
					arguments[i]->Data = value;
					break;
				}
			}
		}
		Enter_Macro(macro, arguments);
		return;
	}

	// The run is over: report, publish the points, and leave the stack.
	const massscene::LayoutParams& params = session->params;
	Debug_Info("#layout at line %d: %s placed %ld of %ld points in %ld tries, %.3f s\n", (int)session->line,
	           Placement_Name(params), run.found(), params.count, run.tries_total(), Seconds_Since(session->start));
	if (run.stopped_early())
	{
		const bool no_inside = params.placement == massscene::Placement::Inside &&
		                       Find_Part_Without_Inside(session->object) != NULL;
		Layout_Session::Warning_At(*this, session->at,
		                           "#layout at line %d: gave up after %ld unsuccessful tries in a row; found %ld of %ld points%s",
		                           (int)session->line, params.tries, run.found(), params.count,
		                           no_inside ? "; the object is, or has a part that is, a surface without an inside (a mesh "
		                                       "without inside_vector, a triangle, a bicubic_patch, ...), where 'inside' never "
		                                       "finds a point: give a closed mesh an inside_vector." : ".");
	}

	if (!session->into.empty())
	{
		const std::vector<massscene::Vec3>& points = run.points();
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
		// As #declare: replace the identifier where it is visible, else make it global.
		SYM_ENTRY *entry = NULL;
		for (int table = Table_Index; table > 0 && entry == NULL; --table)
			entry = Find_Symbol(table, session->into.c_str());
		if (entry != NULL)
			Destroy_Ident_Data(entry->Data, entry->Token_Number);
		else
			entry = Add_Symbol(1, session->into.c_str(), ARRAY_ID_TOKEN);
		entry->Token_Number = ARRAY_ID_TOKEN;
		entry->Data = array;
		Mass_Scene_Arrays_Changed();
	}

	Mass_Scene_State::Release(Mass_Scene().layouts, session);
	Cond_Stack[CS_Index].Layout = NULL;
	--CS_Index;
}

}
