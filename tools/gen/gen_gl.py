#!/usr/bin/env python3
"""Generate miniGL's public GL header and API glue from Khronos' gl.xml.

miniGL exports every GL entry point under an ``mgl`` prefix (mglClear, ...) so
that it can live in the same process as a real libGL / libOSMesa, which export
the plain ``gl`` names.  The generated GL/gl.h maps each ``gl`` name onto the
``mgl`` export with a ``#define`` (as Mesa's old gl_mangle.h did), so ordinary
OpenGL source code compiles against miniGL unchanged.

Outputs (each written only when its content changes, so that CMake does not
rebuild dependents needlessly):

  --out-header  GL/gl.h: typedefs, enums, mangling #defines, prototypes and
                glext.h-style PFN...PROC typedefs.
  --out-procs   C++ source with a sorted table of {gl name, mgl address} and
                mgl::api::lookup_proc(), the back end of GetProcAddress.
  --out-stubs   C++ source defining every selected command that none of the
                --scan sources defines; each stub reports itself through
                mgl::api::unimplemented() (when executed: a stub of a command
                that display lists compile is compiled like any other).
  --out-list-cases   C++ table (an .inc) for the display-list tests: every GL
                1.0-1.5 command called once with placeholder arguments, marked
                whether GL 1.5 § 5.4 compiles it into a list.
  --out-list-current C++ source of the differential tests' table of every
                command that sets a current vertex attribute (glColor*,
                glTexCoord*, glFogCoord*, ...), each called with values that
                differ from the defaults; compiled against either library's headers.

"The API" is GL_VERSION_1_0 .. GL_VERSION_1_5 of api "gl" plus the
requirements of every --extension.  Only the Python standard library is used.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

# The core versions miniGL implements, in registry order.
CORE_FEATURES = [
    "GL_VERSION_1_0",
    "GL_VERSION_1_1",
    "GL_VERSION_1_2",
    "GL_VERSION_1_3",
    "GL_VERSION_1_4",
    "GL_VERSION_1_5",
]

API = "gl"

# The extensions whose functionality GL 1.1-1.5 took into the core (GL 1.5
# specification, appendices C-F), as far as Mesa 22.3.6's OSMesa advertises them,
# in the order of Mesa's GL_EXTENSIONS string (the order of its extension table),
# together with the three extensions miniGL offered before.  Each gets its name
# macro, its enums and its commands in GL/gl.h, as Mesa's headers give them to
# every program.  GL_EXTENSIONS lists the ones whose commands (and NEEDS below)
# are all implemented, in this order, so the string is the subsequence of Mesa's
# that miniGL can honour.
MESA_EXTENSIONS = [
    "GL_ARB_multisample",
    "GL_EXT_bgra",
    "GL_EXT_blend_color",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_copy_texture",
    "GL_EXT_subtexture",
    "GL_EXT_texture_object",
    "GL_EXT_vertex_array",
    "GL_EXT_compiled_vertex_array",
    "GL_EXT_texture",
    "GL_EXT_texture3D",
    "GL_ARB_point_parameters",
    "GL_EXT_draw_range_elements",
    "GL_EXT_packed_pixels",
    "GL_EXT_point_parameters",
    "GL_EXT_rescale_normal",
    "GL_EXT_separate_specular_color",
    "GL_EXT_texture_edge_clamp",
    "GL_SGIS_generate_mipmap",
    "GL_SGIS_texture_border_clamp",
    "GL_SGIS_texture_edge_clamp",
    "GL_SGIS_texture_lod",
    "GL_ARB_multitexture",
    "GL_IBM_texture_mirrored_repeat",
    "GL_3DFX_texture_compression_FXT1",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_add",
    "GL_ARB_transpose_matrix",
    "GL_EXT_blend_func_separate",
    "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_secondary_color",
    "GL_EXT_texture_env_add",
    "GL_EXT_texture_lod_bias",
    "GL_INGR_blend_func_separate",
    "GL_NV_blend_square",
    "GL_ARB_texture_border_clamp",
    "GL_ARB_texture_compression",
    "GL_EXT_texture_compression_s3tc",
    "GL_EXT_texture_env_combine",
    "GL_ARB_depth_texture",
    "GL_ARB_occlusion_query",
    "GL_ARB_shadow",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3",
    "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_window_pos",
    "GL_EXT_texture_cube_map",
    "GL_EXT_shadow_funcs",
    "GL_EXT_stencil_wrap",
    "GL_ARB_vertex_buffer_object",
    "GL_EXT_blend_equation_separate",
    "GL_ARB_draw_instanced",
]

# Commands Mesa's own registry (src/mapi/glapi/gen/gl_API.xml) treats as the core
# command and gl.xml does not record as aliases; they forward like aliases.  The
# EXT_vertex_array pointers take an element count that GL 1.1 dropped and that
# Mesa ignores: only the parameters the core command names are passed on.
MESA_ALIASES = {
    "glAreTexturesResidentEXT": "glAreTexturesResident",
    "glDeleteTexturesEXT": "glDeleteTextures",
    "glGenTexturesEXT": "glGenTextures",
    "glIsTextureEXT": "glIsTexture",
    "glColorPointerEXT": "glColorPointer",
    "glEdgeFlagPointerEXT": "glEdgeFlagPointer",
    "glIndexPointerEXT": "glIndexPointer",
    "glNormalPointerEXT": "glNormalPointer",
    "glTexCoordPointerEXT": "glTexCoordPointer",
    "glVertexPointerEXT": "glVertexPointer",
}

# What an extension without commands of its own (or with more to it than its
# commands) needs implemented before GL_EXTENSIONS may name it: the core
# commands that accept its enums.
_TEXTURE = ["glTexImage2D", "glTexParameteri", "glTexEnvi"]
NEEDS = {
    "GL_ARB_multisample": ["glSampleCoverage"],
    "GL_EXT_bgra": ["glReadPixels", "glDrawPixels", "glTexImage2D"],
    "GL_EXT_blend_subtract": ["glBlendEquation"],
    "GL_EXT_texture_object": ["glGenTextures", "glDeleteTextures", "glIsTexture",
                              "glAreTexturesResident"],
    "GL_EXT_texture": _TEXTURE,
    "GL_EXT_packed_pixels": ["glReadPixels", "glDrawPixels", "glTexImage2D"],
    "GL_EXT_rescale_normal": ["glEnable"],
    "GL_EXT_separate_specular_color": ["glLightModeli"],
    "GL_EXT_texture_edge_clamp": _TEXTURE,
    "GL_SGIS_generate_mipmap": _TEXTURE,
    "GL_SGIS_texture_border_clamp": _TEXTURE,
    "GL_SGIS_texture_edge_clamp": _TEXTURE,
    "GL_SGIS_texture_lod": _TEXTURE,
    "GL_IBM_texture_mirrored_repeat": _TEXTURE,
    "GL_ARB_texture_cube_map": _TEXTURE + ["glTexGeni"],
    "GL_ARB_texture_env_add": _TEXTURE,
    "GL_EXT_texture_env_add": _TEXTURE,
    "GL_EXT_texture_lod_bias": _TEXTURE,
    "GL_NV_blend_square": ["glBlendFunc"],
    "GL_ARB_texture_border_clamp": _TEXTURE,
    "GL_3DFX_texture_compression_FXT1": ["glCompressedTexImage2D", "glCompressedTexSubImage2D"] + _TEXTURE,
    "GL_EXT_texture_compression_s3tc": ["glCompressedTexImage2D", "glCompressedTexSubImage2D"] + _TEXTURE,
    "GL_EXT_texture_env_combine": _TEXTURE,
    "GL_ARB_depth_texture": _TEXTURE,
    "GL_ARB_shadow": _TEXTURE,
    "GL_ARB_texture_env_combine": _TEXTURE,
    "GL_ARB_texture_env_crossbar": _TEXTURE,
    "GL_ARB_texture_env_dot3": _TEXTURE,
    "GL_ARB_texture_mirrored_repeat": _TEXTURE,
    "GL_EXT_texture_cube_map": _TEXTURE + ["glTexGeni"],
    "GL_EXT_shadow_funcs": _TEXTURE,
    "GL_EXT_stencil_wrap": ["glStencilOp"],
    "GL_EXT_fog_coord": ["glFogi"],
}

# gl.xml defines most types in terms of <KHR/khrplatform.h>.  The header must
# stand alone (khrplatform.h is not guaranteed to be installed, and including
# it would drag its own macros into every user), so the khronos_* names are
# replaced by the exact types khrplatform.h picks.  These are the same on every
# platform miniGL cares about, except the pointer-sized ones, which differ on
# LLP64 Windows; those are emitted under #if defined(_WIN64).  Using the same
# underlying types as khrplatform.h keeps C++ name mangling of user functions
# taking e.g. GLintptr identical to builds against Mesa's headers.
KHRONOS_TYPES = {
    "khronos_int8_t": "signed char",
    "khronos_uint8_t": "unsigned char",
    "khronos_int16_t": "signed short int",
    "khronos_uint16_t": "unsigned short int",
    "khronos_int32_t": "int32_t",
    "khronos_uint32_t": "uint32_t",
    "khronos_int64_t": "int64_t",
    "khronos_uint64_t": "uint64_t",
    "khronos_float_t": "float",
    "khronos_intptr_t": "signed long int",
    "khronos_uintptr_t": "unsigned long int",
    "khronos_ssize_t": "signed long int",
    "khronos_usize_t": "unsigned long int",
}
KHRONOS_TYPES_WIN64 = {
    "khronos_intptr_t": "signed long long int",
    "khronos_uintptr_t": "unsigned long long int",
    "khronos_ssize_t": "signed long long int",
    "khronos_usize_t": "unsigned long long int",
}
STDINT_TYPES = ("int32_t", "uint32_t", "int64_t", "uint64_t")

# Definition lines in the hand-written sources.  Non-greedy so that a one-line
# definition that calls another mgl function is attributed to its own name.
DEFINITION_RE = re.compile(r"^MGLAPI\b.*?\bmgl(\w+)\s*\(")

# GL 1.5 § 5.4: the commands that are executed at once when called while a display list
# is being compiled, never compiled into it. Beside these, IsEnabled and "all of the Get
# commands" (chapter 6, with the Is* queries); NewList and EndList delimit the list.
NOT_COMPILED_IN_LISTS = {
    "glIsList", "glGenLists", "glDeleteLists", "glNewList", "glEndList",
    "glFeedbackBuffer", "glSelectBuffer", "glRenderMode",
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glSecondaryColorPointer",
    "glIndexPointer", "glEdgeFlagPointer", "glFogCoordPointer", "glTexCoordPointer",
    "glInterleavedArrays", "glEnableClientState", "glDisableClientState", "glClientActiveTexture",
    "glPushClientAttrib", "glPopClientAttrib",
    "glReadPixels", "glPixelStoref", "glPixelStorei",
    "glGenTextures", "glDeleteTextures", "glAreTexturesResident",
    "glGenQueries", "glDeleteQueries",
    "glGenBuffers", "glDeleteBuffers", "glBindBuffer", "glBufferData", "glBufferSubData",
    "glMapBuffer", "glUnmapBuffer",
    "glFlush", "glFinish",
}


def compiled_in_lists(name: str) -> bool:
    """True when GL 1.5 § 5.4 compiles the command into a display list."""
    if name in NOT_COMPILED_IN_LISTS:
        return False
    return not (name.startswith("glGet") or name.startswith("glIs"))


class GenError(Exception):
    pass


# --------------------------------------------------------------------------
# Registry model
# --------------------------------------------------------------------------


@dataclass
class Param:
    text: str  # full C declaration, e.g. "const GLfloat *v"
    type_text: str  # the same without the name, e.g. "const GLfloat *"
    ptypes: list[str]


@dataclass
class Command:
    name: str  # gl name, e.g. "glClear"
    ret: str  # return type text, e.g. "void" or "const GLubyte *"
    ptypes: list[str]  # <ptype>s used by the return type
    params: list[Param]
    alias: str | None = None  # the command gl.xml says this one is an alias of

    @property
    def mgl_name(self) -> str:
        return "m" + self.name

    @property
    def pfn_name(self) -> str:
        return "PFN" + self.name.upper() + "PROC"

    def param_list(self, named: bool = True) -> str:
        if not self.params:
            return "void"
        return ", ".join(p.text if named else p.type_text for p in self.params)


@dataclass
class TypeDef:
    name: str
    text: str  # C text as in the registry (khronos_* names not yet replaced)
    requires: str | None


@dataclass
class Enum:
    name: str
    value: str  # C literal including any u/ull suffix


@dataclass
class Section:
    """One <feature> or <extension>: what it contributes, deduplicated."""

    name: str
    enums: list[str] = field(default_factory=list)
    # False for the section of aliases gathered from extensions not selected: it
    # has no name macro.
    is_extension: bool = True
    commands: list[str] = field(default_factory=list)
    types: list[str] = field(default_factory=list)


def _norm(text: str) -> str:
    return " ".join(text.split())


def _c_text(elem: ET.Element, skip_name: bool = False) -> str:
    """Flatten a <proto>/<param>/<type> element back into C text."""
    parts = [elem.text or ""]
    for child in elem:
        if child.tag == "apientry":
            parts.append("APIENTRY")
        elif child.tag == "name" and skip_name:
            pass
        else:
            parts.append("".join(child.itertext()))
        parts.append(child.tail or "")
    return "".join(parts)


def _api_matches(elem: ET.Element) -> bool:
    api = elem.get("api")
    return api is None or api == API


class Registry:
    def __init__(self, path: str):
        try:
            self.root = ET.parse(path).getroot()
        except (OSError, ET.ParseError) as exc:
            raise GenError(f"cannot read {path}: {exc}") from exc
        self.types: dict[str, TypeDef] = {}
        self.type_order: list[str] = []
        self.enums: dict[str, Enum] = {}
        self.commands: dict[str, Command] = {}
        self._load_types()
        self._load_enums()
        self._load_commands()

    def _load_types(self) -> None:
        for t in self.root.iterfind("types/type"):
            if not _api_matches(t):
                continue
            name = t.get("name")
            if name is None:
                n = t.find("name")
                name = n.text if n is not None else None
            if not name or name in self.types:
                continue
            text = _c_text(t).strip()
            self.types[name] = TypeDef(name, text, t.get("requires"))
            self.type_order.append(name)

    def _load_enums(self) -> None:
        # Some names have per-API values (GL_ACTIVE_PROGRAM_EXT differs between
        # gl and gles2); only the gl (or API-neutral) definition counts.
        for e in self.root.iterfind("enums/enum"):
            if not _api_matches(e):
                continue
            name, value = e.get("name"), e.get("value")
            if name in self.enums:
                continue
            if value is None:
                raise GenError(f"enum {name} has no value")
            # The registry tags the few values that do not fit a signed int
            # ("u", "ull"); glext.h spells them with the C suffix, so do we.
            suffix = e.get("type") or ""
            self.enums[name] = Enum(name, value + suffix)

    def _load_commands(self) -> None:
        for c in self.root.iterfind("commands/command"):
            proto = c.find("proto")
            name = proto.findtext("name")
            if name in self.commands:
                continue
            params = []
            for p in c.findall("param"):
                if not _api_matches(p):
                    continue
                params.append(
                    Param(
                        text=_norm(_c_text(p)),
                        type_text=_norm(_c_text(p, skip_name=True)),
                        ptypes=[pt.text for pt in p.iter("ptype")],
                    )
                )
            self.commands[name] = Command(
                name=name,
                ret=_norm(_c_text(proto, skip_name=True)),
                ptypes=[pt.text for pt in proto.iter("ptype")],
                params=params,
                alias=c.find("alias").get("name") if c.find("alias") is not None else None,
            )

    # -- selection ---------------------------------------------------------

    def _blocks(self, elem: ET.Element, tag: str) -> list[ET.Element]:
        # miniGL is a compatibility-profile implementation: core-only blocks
        # (which only ever *remove* or re-add things for 3.2+) do not apply.
        return [
            b
            for b in elem.findall(tag)
            if _api_matches(b) and b.get("profile") != "core"
        ]

    def select(self, extensions: list[str]) -> list[Section]:
        """GL 1.0-1.5, then `extensions`, then MESA_EXTENSIONS; then every alias
        gl.xml records for a selected command (see select_aliases)."""
        features = {
            f.get("name"): f
            for f in self.root.iterfind("feature")
            if f.get("api") == API
        }
        extension_elems = {x.get("name"): x for x in self.root.iterfind("extensions/extension")}

        sources: list[ET.Element | str] = []
        for name in CORE_FEATURES:
            if name not in features:
                raise GenError(f"gl.xml has no <feature api=\"gl\" name=\"{name}\">")
            sources.append(features[name])
        for name in extensions:
            x = extension_elems.get(name)
            if x is None:
                raise GenError(f"unknown extension {name}")
            if API not in (x.get("supported") or "").split("|"):
                raise GenError(f"extension {name} is not supported for api {API!r} "
                               f"(supported=\"{x.get('supported')}\")")
            sources.append(x)
        for name in MESA_EXTENSIONS:
            if name in extensions:
                continue
            # A few (GL_EXT_texture_edge_clamp) are not in the registry: they
            # contribute their name macro only.
            sources.append(extension_elems.get(name, name))

        sections: list[Section] = []
        seen_enums: set[str] = set()
        seen_commands: set[str] = set()
        seen_types: set[str] = set()
        for src in sources:
            if isinstance(src, str):
                sections.append(Section(src))
                continue
            sec = Section(src.get("name"))
            for req in self._blocks(src, "require"):
                for item in req:
                    name = item.get("name")
                    if item.tag == "enum" and name not in seen_enums:
                        if name not in self.enums:
                            raise GenError(f"{sec.name} requires undefined enum {name}")
                        seen_enums.add(name)
                        sec.enums.append(name)
                    elif item.tag == "command" and name not in seen_commands:
                        if name not in self.commands:
                            raise GenError(f"{sec.name} requires undefined command {name}")
                        seen_commands.add(name)
                        sec.commands.append(name)
                    elif item.tag == "type" and name not in seen_types:
                        seen_types.add(name)
                        sec.types.append(name)
            sections.append(sec)

        # GL 1.0-1.5 contain no <remove>, but honour any that an included
        # feature might carry so the selection stays correct if the list grows.
        for src in sources:
            if isinstance(src, str):
                continue
            for rem in self._blocks(src, "remove"):
                for item in rem:
                    name = item.get("name")
                    for s in sections:
                        for lst in (s.enums, s.commands, s.types):
                            if name in lst:
                                lst.remove(name)
        self.select_aliases(sections, extension_elems)
        return sections

    def alias_target(self, name: str) -> str | None:
        """The command `name` is an alias of, following chains; None if none."""
        target = self.commands[name].alias or MESA_ALIASES.get(name)
        seen = {name}
        while target and self.commands.get(target) and self.commands[target].alias:
            if target in seen:
                raise GenError(f"alias cycle through {target}")
            seen.add(target)
            target = self.commands[target].alias
        return target

    def select_aliases(self, sections: list[Section], extension_elems: dict[str, ET.Element]) -> None:
        """Every command of a gl extension that gl.xml records as an alias of a
        selected command (glActiveTextureARB -> glActiveTexture) joins the API:
        in its extension's section when that is selected, else in a last section
        of its own.  An alias is never a separate implementation: it forwards."""
        selected = {c for s in sections for c in s.commands}
        by_name = {s.name: s for s in sections}
        others = Section("aliases from other extensions", is_extension=False)
        for x in extension_elems.values():
            if API not in (x.get("supported") or "").split("|"):
                continue
            for req in self._blocks(x, "require"):
                for item in req:
                    name = item.get("name")
                    if item.tag != "command" or name in selected or name not in self.commands:
                        continue
                    target = self.alias_target(name)
                    if target not in selected or self.commands[target].alias:
                        continue
                    selected.add(name)
                    by_name.get(x.get("name"), others).commands.append(name)
        if others.commands:
            sections.append(others)

    def forwards_to(self, name: str, selected: set[str]) -> str | None:
        """For a selected alias, the selected command it forwards to."""
        target = self.alias_target(name)
        return target if target in selected and target != name else None

    def needed_types(self, sections: list[Section]) -> list[str]:
        """Types named by the features plus everything the commands use,
        closed over 'requires', in registry order."""
        wanted: set[str] = set()
        pending: list[str] = []
        for sec in sections:
            pending.extend(sec.types)
            for cname in sec.commands:
                cmd = self.commands[cname]
                pending.extend(cmd.ptypes)
                for p in cmd.params:
                    pending.extend(p.ptypes)
        while pending:
            name = pending.pop()
            if name in wanted or name == "khrplatform":
                continue
            if name not in self.types:
                raise GenError(f"type {name} is used but not defined in <types>")
            wanted.add(name)
            req = self.types[name].requires
            if req:
                pending.append(req)
        return [t for t in self.type_order if t in wanted]


# --------------------------------------------------------------------------
# Emitters
# --------------------------------------------------------------------------


def _substitute_khronos(text: str, table: dict[str, str]) -> str:
    return re.sub(r"\bkhronos_\w+\b", lambda m: table.get(m.group(0), m.group(0)), text)


def _typedef_lines(td: TypeDef) -> list[str]:
    plain = _substitute_khronos(td.text, KHRONOS_TYPES)
    win64 = _substitute_khronos(td.text, {**KHRONOS_TYPES, **KHRONOS_TYPES_WIN64})
    if "khronos_" in plain:
        raise GenError(f"type {td.name} uses an unmapped khrplatform type: {td.text}")
    if plain == win64:
        return plain.splitlines()
    return ["#if defined(_WIN64)", *win64.splitlines(), "#else", *plain.splitlines(), "#endif"]


def _define(name: str, value: str) -> str:
    # Pad to a column for readability; longer names just get one space.
    return f"#define {name:<44} {value}"


def _decl_ret(ret: str) -> str:
    # "const GLubyte *" + "APIENTRY" reads best without the gap glext.h leaves.
    return ret if ret.endswith("*") else ret + " "


def emit_header(reg: Registry, sections: list[Section], extensions: list[str]) -> str:
    types = reg.needed_types(sections)
    n_enums = sum(len(s.enums) for s in sections)
    n_commands = sum(len(s.commands) for s in sections)
    typedef_lines = [line for t in types for line in _typedef_lines(reg.types[t])]
    needs_stdint = any(re.search(rf"\b{t}\b", line) for line in typedef_lines for t in STDINT_TYPES)

    ext_text = ", ".join(extensions) if extensions else "none"
    out: list[str] = []
    w = out.append
    w("/*")
    w(" * GL/gl.h for miniGL -- GENERATED by tools/gen/gen_gl.py from Khronos' gl.xml.")
    w(" * Do not edit; change the generator (or its --extension list) instead.")
    w(" *")
    w(" * API: OpenGL 1.0-1.5 (api \"gl\", compatibility profile)")
    w(f" * Extensions: {ext_text}")
    w(f" * {n_enums} enums, {n_commands} commands.")
    w(" *")
    w(" * miniGL exports each entry point as mgl<Name>; the #define in front of each")
    w(" * prototype maps the standard gl<Name> onto it, so regular GL code compiles")
    w(" * unchanged and miniGL can share a process with a libGL/libOSMesa.")
    w(" * Define MGL_NO_PFN_TYPEDEFS to suppress the PFN...PROC typedefs.")
    w(" */")
    w("#ifndef __gl_h_")
    w("#define __gl_h_")
    w("/* Also the guard Mesa/SGI headers use; GLU and GLUT headers test both. */")
    w("#define __GL_H__")
    w("")
    if needs_stdint:
        w("#include <stdint.h>")
        w("")
    w("#ifndef MGL_EXPORT")
    w("#  if defined(__GNUC__) || defined(__clang__)")
    w("#    define MGL_EXPORT __attribute__((visibility(\"default\")))")
    w("#  else")
    w("#    define MGL_EXPORT")
    w("#  endif")
    w("#endif")
    w("")
    w("/* Conventional macros that GLU, GLUT and glext.h expect gl.h to provide. */")
    w("#ifndef GLAPI")
    w("#  define GLAPI MGL_EXPORT")
    w("#endif")
    w("#ifndef APIENTRY")
    w("#  if defined(_WIN32) && !defined(__CYGWIN__)")
    w("#    define APIENTRY __stdcall")
    w("#  else")
    w("#    define APIENTRY")
    w("#  endif")
    w("#endif")
    w("#ifndef APIENTRYP")
    w("#  define APIENTRYP APIENTRY *")
    w("#endif")
    w("#ifndef GLAPIENTRY")
    w("#  define GLAPIENTRY APIENTRY")
    w("#endif")
    w("#ifndef GLAPIENTRYP")
    w("#  define GLAPIENTRYP GLAPIENTRY *")
    w("#endif")
    w("")
    w("#ifdef __cplusplus")
    w('extern "C" {')
    w("#endif")
    w("")
    w("/* Types (khrplatform.h types resolved to what khrplatform.h would pick). */")
    out.extend(typedef_lines)
    w("")
    w("/* Versions and extensions provided; glext.h skips its blocks for these. */")
    for sec in sections:
        if sec.is_extension:
            w(f"#define {sec.name} 1")
    w("")
    for sec in sections:
        if not sec.enums:
            continue
        w(f"/* {sec.name} */")
        for name in sec.enums:
            w(_define(name, reg.enums[name].value))
        w("")
    w("#ifndef MGL_NO_PFN_TYPEDEFS")
    for sec in sections:
        if not sec.commands:
            continue
        w(f"/* {sec.name} */")
        for cname in sec.commands:
            cmd = reg.commands[cname]
            w(f"typedef {_decl_ret(cmd.ret)}(APIENTRYP {cmd.pfn_name})({cmd.param_list()});")
        w("")
    w("#endif /* MGL_NO_PFN_TYPEDEFS */")
    w("")
    for sec in sections:
        if not sec.commands:
            continue
        w(f"/* {sec.name} */")
        for cname in sec.commands:
            cmd = reg.commands[cname]
            w(f"#define {cmd.name} {cmd.mgl_name}")
            w(f"MGL_EXPORT {_decl_ret(cmd.ret)}APIENTRY {cmd.mgl_name}({cmd.param_list()});")
        w("")
    w("#ifdef __cplusplus")
    w("}")
    w("#endif")
    w("")
    w("#endif /* __gl_h_ */")
    return "\n".join(out) + "\n"


def _param_name(p: Param) -> str:
    m = re.search(r"(\w+)\s*$", p.text)
    if not m:
        raise GenError(f"parameter without a name: {p.text}")
    return m.group(1)


def emit_glext(sections: list[Section]) -> str:
    names = [s.name for s in sections if s.is_extension and not s.name.startswith("GL_VERSION_")]
    out = [
        "/*",
        " * GL/glext.h for miniGL -- GENERATED by tools/gen/gen_gl.py from Khronos' gl.xml.",
        " *",
        " * Everything miniGL offers beyond GL 1.1 is already in GL/gl.h, declared",
        " * unconditionally (GL_GLEXT_PROTOTYPES is not needed) and mapped onto the mgl*",
        " * exports: the GL 1.2-1.5 commands, GL_ARB_imaging, and these extensions with",
        " * their ARB/EXT command and enum names:",
        *[f" *   {n}" for n in names],
        " * This header exists so that programs including <GL/glext.h> find miniGL's",
        " * declarations instead of a system glext.h that would declare the plain",
        " * gl* names a second time.",
        " */",
        "#ifndef __gl_glext_h_",
        "#define __gl_glext_h_",
        "#define __glext_h_",
        "",
        "#include <GL/gl.h>",
        "",
        "/* The registry revision this header's declarations follow (Mesa 22.3's glext.h). */",
        "#ifndef GL_GLEXT_VERSION",
        "#define GL_GLEXT_VERSION 20220530",
        "#endif",
        "",
        "#endif /* __gl_glext_h_ */",
    ]
    return "\n".join(out) + "\n"


# A declaration of a public non-GL export in miniGL's headers: MGL_EXPORT or any
# MGL*_API macro (MGL_CONTEXT_API, MGLTB_API, ...) before an mgl* (mglu*, mgltb*) name.
EXPORT_DECL_RE = re.compile(r"^\s*(?:MGL_EXPORT|MGL\w*_API)\b.*?\b(mgl\w+)\s*\(")


def header_exports(paths: list[str]) -> list[str]:
    names: list[str] = []
    for path in paths:
        try:
            with open(path, encoding="utf-8") as f:
                for line in f:
                    m = EXPORT_DECL_RE.match(line)
                    if m and m.group(1) not in names:
                        names.append(m.group(1))
        except OSError as exc:
            raise GenError(f"cannot read {path}: {exc}") from exc
    return names


def emit_version_script(names: list[str], comment: str) -> str:
    out = [f"/* GENERATED by tools/gen/gen_gl.py -- {comment} */", "{", "  global:"]
    out += [f"    {n};" for n in names]
    out += ["  local:", "    *;", "};"]
    return "\n".join(out) + "\n"


def dropin_names(commands: list[str], exports: list[str]) -> list[tuple[str, str]]:
    """(standard name, miniGL export) for the drop-in libraries: every GL command
    and the OSMesa API."""
    pairs = [(c, "m" + c) for c in commands]
    pairs += [(e[3:], e) for e in exports if e.startswith("mglOSMesa")]
    return pairs


def emit_procs(reg: Registry, sections: list[Section]) -> str:
    # Python's default str ordering is by code point, which for these ASCII
    # names is exactly strcmp order -- the binary search relies on it.
    names = sorted(c for s in sections for c in s.commands)
    out: list[str] = []
    w = out.append
    w("// GENERATED by tools/gen/gen_gl.py from Khronos' gl.xml -- do not edit.")
    w("// Name -> address table behind GetProcAddress: every GL command miniGL exports,")
    w("// keyed by its standard gl* name and sorted by strcmp for binary search.")
    w("")
    w("#include <GL/gl.h>")
    w("")
    w("#include <algorithm>")
    w("#include <cstddef>")
    w("#include <cstring>")
    w("")
    selected = set(names)
    aliases = [(n, reg.forwards_to(n, selected)) for n in names]
    aliases = [(n, t) for n, t in aliases if t]
    w("// The ARB/EXT names gl.xml records as aliases of core commands forward to them.")
    w('extern "C" {')
    for name, target in aliases:
        cmd, tgt = reg.commands[name], reg.commands[target]
        mine = [_param_name(p) for p in cmd.params]
        theirs = [_param_name(p) for p in tgt.params]
        if all(n in mine for n in theirs):
            args = ", ".join(theirs)  # by name: drops what the core command lost
        elif len(mine) == len(theirs):
            args = ", ".join(mine)
        else:
            raise GenError(f"{name} and its alias {target} differ in their parameters")
        ret = "" if cmd.ret == "void" else "return "
        used = set(args.split(", "))
        sig = ", ".join(p.text if n in used else p.type_text for p, n in zip(cmd.params, mine)) or "void"
        w(f"MGL_EXPORT {_decl_ret(cmd.ret)}APIENTRY {cmd.mgl_name}({sig}) "
          f"{{ {ret}{tgt.mgl_name}({args}); }}")
    w("}")
    w("")
    w("namespace mgl::api {")
    w("")
    w("struct ProcEntry {")
    w("    const char* name;")
    w("    void (*address)();")
    w("};")
    w("")
    w("extern const ProcEntry kProcTable[];")
    w("extern const std::size_t kProcCount;")
    w("void (*lookup_proc(const char* name))();")
    w("")
    w("const ProcEntry kProcTable[] = {")
    for name in names:
        cmd = reg.commands[name]
        w(f'    {{"{name}", reinterpret_cast<void (*)()>(&{cmd.mgl_name})}},')
    w("};")
    w("")
    w("const std::size_t kProcCount = sizeof(kProcTable) / sizeof(kProcTable[0]);")
    w("")
    w("void (*lookup_proc(const char* name))() {")
    w("    if (name == nullptr) {")
    w("        return nullptr;")
    w("    }")
    w("    const ProcEntry* const end = kProcTable + kProcCount;")
    w("    const ProcEntry* it = std::lower_bound(")
    w("        kProcTable, end, name,")
    w("        [](const ProcEntry& e, const char* n) { return std::strcmp(e.name, n) < 0; });")
    w("    if (it != end && std::strcmp(it->name, name) == 0) {")
    w("        return it->address;")
    w("    }")
    w("    return nullptr;")
    w("}")
    w("")
    w("}  // namespace mgl::api")
    return "\n".join(out) + "\n"


def implemented_extensions(reg: Registry, sections: list[Section], implemented: set[str]) -> list[str]:
    """MESA_EXTENSIONS (and the --extension ones, at their place in Mesa's order)
    whose commands and NEEDS are all implemented: the GL_EXTENSIONS string."""
    by_name = {s.name: s for s in sections}
    selected = {c for s in sections for c in s.commands}
    listed = []
    for name in MESA_EXTENSIONS:
        sec = by_name.get(name)
        needs = list(NEEDS.get(name, [])) + (sec.commands if sec else [])
        needs = [reg.forwards_to(c, selected) or c for c in needs]
        if all(c in implemented for c in needs):
            listed.append(name)
    return listed


def emit_stubs(reg: Registry, sections: list[Section], implemented: set[str]) -> tuple[str, int]:
    selected = {c for s in sections for c in s.commands}
    out: list[str] = []
    w = out.append
    w("// GENERATED by tools/gen/gen_gl.py from Khronos' gl.xml -- do not edit.")
    w("// Every selected GL command that no hand-written source defines (no symbol")
    w("// mglName in the scanned objects) gets a stub here that reports the call and")
    w("// returns a value-initialised result.  Parameter names are omitted so that")
    w("// -Wunused-parameter stays quiet.  Aliases (glActiveTextureARB) forward to")
    w("// their core command in proc_table.cpp and need no stub.  The GL_EXTENSIONS")
    w("// string is made here too, because only here is it known what is implemented.")
    w("")
    w("#include <GL/gl.h>")
    w("")
    w('#include "api/unimplemented.hpp"')
    n_stubs = 0
    for sec in sections:
        todo = [c for c in sec.commands if c not in implemented and not reg.forwards_to(c, selected)]
        if not todo:
            continue
        w("")
        w(f"// {sec.name}")
        for cname in todo:
            cmd = reg.commands[cname]
            body = f'::mgl::api::unimplemented("{cmd.name}");'
            if sec.name in CORE_FEATURES and compiled_in_lists(cmd.name):
                # Compiled like the command it stands for: the gap shows when the list runs.
                ret = " return {};" if cmd.ret != "void" else " return;"
                body = f'if (::mgl::api::compile_unimplemented("{cmd.name}")){ret} ' + body
            if cmd.ret != "void":
                # `return {};` rather than `return T{};`: T may be a pointer
                # type such as "const GLubyte *", which T{} cannot spell.
                body += " return {};"
            w(f"MGLAPI {_decl_ret(cmd.ret)}APIENTRY {cmd.mgl_name}({cmd.param_list(named=False)}) {{ {body} }}")
            n_stubs += 1
    w("")
    w("namespace mgl {")
    w("// The extensions of Mesa's GL_EXTENSIONS (Mesa's order) whose commands are all")
    w("// implemented; tools/gen/gen_gl.py's MESA_EXTENSIONS and NEEDS decide.")
    w("extern const char* const kExtensionString;")
    listed = implemented_extensions(reg, sections, implemented)
    w(f'const char* const kExtensionString = "{" ".join(listed)}";')
    w("}  // namespace mgl")
    return "\n".join(out) + "\n", n_stubs


# --------------------------------------------------------------------------
# Display-list test tables
# --------------------------------------------------------------------------

_BASE_TYPES = ("GLbyte", "GLubyte", "GLshort", "GLushort", "GLint", "GLuint", "GLfloat", "GLdouble",
               "GLboolean", "GLenum", "GLsizei", "GLclampf", "GLclampd", "GLbitfield", "GLintptr",
               "GLsizeiptr", "GLchar", "void")


def _placeholder(param: Param) -> str:
    """An argument for a call that is only compiled: zero, or a pointer to zeros."""
    if "*" in param.type_text:
        return f"reinterpret_cast<{param.type_text}>(list_case_zeros)"
    return "{}"


def emit_list_cases(reg: Registry, sections: list[Section]) -> str:
    out: list[str] = []
    w = out.append
    w("// GENERATED by tools/gen/gen_gl.py from Khronos' gl.xml -- do not edit.")
    w("// Every GL 1.0-1.5 command once, with placeholder arguments (zeros; pointers to")
    w("// list_case_zeros, which the includer defines), and whether GL 1.5 § 5.4 compiles")
    w("// it into a display list. The includer defines MGL_LIST_CASE(name, compiled, ...),")
    w("// the call being the variadic argument.")
    for sec in sections:
        if sec.name not in CORE_FEATURES:
            continue
        w(f"// {sec.name}")
        for cname in sec.commands:
            cmd = reg.commands[cname]
            args = ", ".join(_placeholder(p) for p in cmd.params)
            compiled = "true" if compiled_in_lists(cname) else "false"
            w(f"MGL_LIST_CASE({cname}, {compiled}, {cname}({args}))")
    return "\n".join(out) + "\n"


# The commands that only set a current vertex attribute (GL 1.5 § 2.7): observable by
# glGet of the current values. (glIndex* is left out: colour-index mode is not offered.)
CURRENT_VALUE_RE = re.compile(
    r"^gl(?:(?:Color|SecondaryColor|Normal|TexCoord|MultiTexCoord)[1-4]|FogCoord|EdgeFlag)(?:[bsifd]|u[bsi])?v?$")

# Per component type, a step that stays in range for four components and converts
# exactly (normalized or not).
_CURRENT_STEP = {"GLbyte": "20", "GLubyte": "40", "GLshort": "3000", "GLushort": "6000",
                 "GLint": "300000000", "GLuint": "600000000", "GLfloat": "0.125f", "GLdouble": "0.125"}


def _component_value(type_name: str, k: int) -> str:
    if type_name == "GLboolean":
        return "GL_FALSE"
    step = _CURRENT_STEP[type_name]
    if type_name in ("GLfloat", "GLdouble"):
        suffix = "f" if type_name == "GLfloat" else ""
        return f"{0.125 * (k + 2)}{suffix}"
    return f"{type_name}({int(step) * (k + 1)})"


def emit_list_current(reg: Registry, sections: list[Section]) -> str:
    out: list[str] = []
    w = out.append
    w("// GENERATED by tools/gen/gen_gl.py from Khronos' gl.xml -- do not edit.")
    w("// Every GL 1.0-1.5 command that sets a current vertex attribute, called with")
    w("// values other than the defaults (texture unit 0), for the differential display-list")
    w("// tests (tests/api/diff_lists.cpp). Compiled against miniGL's headers and Mesa's.")
    w("#define GL_GLEXT_PROTOTYPES 1")
    w("#include <GL/gl.h>")
    w("")
    w('#include "diff_util.hpp"')
    w("")
    w("namespace mgl::apitest::MGL_SCENE_SIDE {")
    w("")
    w("const std::vector<CommandCase>& current_value_commands() {")
    w("  static const std::vector<CommandCase> table = {")
    for sec in sections:
        if sec.name not in CORE_FEATURES:
            continue
        for cname in sec.commands:
            if not CURRENT_VALUE_RE.match(cname):
                continue
            cmd = reg.commands[cname]
            args: list[str] = []
            pre = ""
            k = 0
            for p in cmd.params:
                base = p.ptypes[0] if p.ptypes else ""
                if base == "GLenum":
                    args.append("GL_TEXTURE0")
                elif "*" in p.type_text:
                    values = ", ".join(_component_value(base, i) for i in range(4))
                    pre = f"static const {base} v[4] = {{{values}}}; "
                    args.append("v")
                else:
                    args.append(_component_value(base, k))
                    k += 1
            w(f'      {{"{cname}", [] {{ {pre}{cname}({", ".join(args)}); }}}},')
    w("  };")
    w("  return table;")
    w("}")
    w("")
    w("}  // namespace mgl::apitest::MGL_SCENE_SIDE")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------
# Driver
# --------------------------------------------------------------------------


def scan_definitions(paths: list[str]) -> dict[str, str]:
    """gl name -> first file that defines its mgl function."""
    found: dict[str, str] = {}
    for path in paths:
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                for line in f:
                    m = DEFINITION_RE.match(line)
                    if m:
                        found.setdefault("gl" + m.group(1), path)
        except OSError as exc:
            raise GenError(f"cannot read scan file {path}: {exc}") from exc
    return found


def scan_objects(paths: list[str]) -> dict[str, str]:
    """gl name -> object file that defines its mgl symbol, read with nm.

    Entry points generated by macros (glVertex2s ... glColor4uiv) are invisible to a
    text scan, so the build hands over its compiled objects instead: what the compiler
    emitted is the authority on what is implemented."""
    found: dict[str, str] = {}
    for path in paths:
        try:
            out = subprocess.run(["nm", "--defined-only", "-g", "-P", path], check=True,
                                 capture_output=True, text=True).stdout
        except (OSError, subprocess.CalledProcessError) as exc:
            raise GenError(f"cannot read symbols of {path}: {exc}") from exc
        for line in out.splitlines():
            fields = line.split()
            if len(fields) >= 2 and fields[1] in "TtWw" and fields[0].startswith("mgl"):
                found.setdefault("gl" + fields[0][3:], path)
    return found


def write_if_changed(path: str, content: str) -> bool:
    try:
        with open(path, encoding="utf-8", newline="") as f:
            if f.read() == content:
                return False
    except FileNotFoundError:
        pass
    parent = os.path.dirname(path)
    if parent:
        os.makedirs(parent, exist_ok=True)
    # Write to a temporary name first so an interrupted run never leaves a
    # truncated file with a fresh timestamp behind.
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(content)
    os.replace(tmp, path)
    return True


def parse_args(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--xml", required=True, help="path to Khronos gl.xml")
    ap.add_argument("--out-header", help="GL/gl.h to write")
    ap.add_argument("--out-glext", help="GL/glext.h to write")
    ap.add_argument("--exports-from", nargs="*", default=[], metavar="HEADER",
                    help="public headers whose MGL_EXPORT / MGL*_API mgl* declarations are exported")
    ap.add_argument("--out-version-script", help="linker version script exporting exactly the API (mgl* names)")
    ap.add_argument("--out-dropin-script", help="linker script defining the standard names (glClear = mglClear)")
    ap.add_argument("--out-dropin-filter", help="C source of libGL.so.1, the filter: one empty function per standard name")
    ap.add_argument("--out-dropin-version-script", help="version script exporting exactly the standard names")
    ap.add_argument("--out-procs", help="C++ proc-table source to write")
    ap.add_argument("--out-stubs", help="C++ stub source to write")
    ap.add_argument("--out-list-cases", help="display-list test table of every command to write")
    ap.add_argument("--out-list-current", help="display-list test table of the current-value commands to write")
    ap.add_argument("--extension", action="append", default=[], metavar="GL_EXT_name",
                    help="extension to add to the API (repeatable)")
    ap.add_argument("--scan", nargs="*", default=[], metavar="SRC",
                    help="hand-written sources whose MGLAPI definitions need no stub")
    ap.add_argument("--scan-objects", nargs="*", default=[], metavar="OBJ",
                    help="compiled objects whose exported mgl* symbols need no stub (read with nm)")
    ap.add_argument("--list-commands", action="store_true",
                    help="print the selected gl* command names, one per line, in feature order")
    ap.add_argument("--warn-extra", action="store_true",
                    help="warn about MGLAPI definitions in --scan files that are not selected commands")
    return ap.parse_args(argv)


def main(argv: list[str]) -> int:
    args = parse_args(argv)
    # Keep the first mention of each extension; order is the caller's.
    extensions = list(dict.fromkeys(args.extension))
    try:
        reg = Registry(args.xml)
        sections = reg.select(extensions)
        commands = [c for s in sections for c in s.commands]
        n_enums = sum(len(s.enums) for s in sections)

        if args.list_commands:
            for c in commands:
                print(c)

        if args.out_header:
            write_if_changed(args.out_header, emit_header(reg, sections, extensions))
        exports = header_exports(args.exports_from)
        api_names = ["m" + c for c in commands] + [e for e in exports if "m" + e[1:] not in commands]
        if args.out_version_script:
            write_if_changed(args.out_version_script, emit_version_script(
                list(dict.fromkeys(api_names)), "libminigl exports the API and nothing else"))
        pairs = dropin_names(commands, exports)
        if args.out_dropin_script:
            lines = ["/* GENERATED by tools/gen/gen_gl.py -- the standard names of the drop-in",
                     "   libraries are the mgl* functions themselves. */"]
            lines += [f"{std} = {mgl};" for std, mgl in pairs]
            write_if_changed(args.out_dropin_script, "\n".join(lines) + "\n")
        if args.out_dropin_filter:
            lines = ["/* GENERATED by tools/gen/gen_gl.py -- libGL.so.1 is an ELF filter (DT_FILTER) on",
                     "   libOSMesa.so.8: the dynamic linker takes every symbol from there. These empty",
                     "   functions only give the filter its symbol table, for linking against it;",
                     "   they never run. */"]
            lines += [f"void {std}(void);\nvoid {std}(void) {{}}" for std, _ in pairs]
            write_if_changed(args.out_dropin_filter, "\n".join(lines) + "\n")
        if args.out_dropin_version_script:
            write_if_changed(args.out_dropin_version_script, emit_version_script(
                [std for std, _ in pairs], "the drop-in libraries export the standard names"))
        if args.out_glext:
            write_if_changed(args.out_glext, emit_glext(sections))
        if args.out_procs:
            write_if_changed(args.out_procs, emit_procs(reg, sections))
        if args.out_list_cases:
            write_if_changed(args.out_list_cases, emit_list_cases(reg, sections))
        if args.out_list_current:
            write_if_changed(args.out_list_current, emit_list_current(reg, sections))
        if args.out_stubs:
            defined = scan_definitions(args.scan)
            for name, path in scan_objects(args.scan_objects).items():
                defined.setdefault(name, path)
            selected = set(commands)
            implemented = selected & set(defined)
            if args.warn_extra:
                for name in sorted(set(defined) - selected):
                    print(f"gen_gl.py: warning: {defined[name]}: m{name} is not a selected GL command",
                          file=sys.stderr)
            text, n_stubs = emit_stubs(reg, sections, implemented)
            write_if_changed(args.out_stubs, text)
            summary = (f"{n_enums} enums, {len(commands)} commands, "
                       f"{len(implemented)} implemented, {n_stubs} stubbed")
        else:
            summary = f"{n_enums} enums, {len(commands)} commands"
        if args.out_header or args.out_procs or args.out_stubs:
            print(f"gen_gl.py: {summary}")
    except GenError as exc:
        print(f"gen_gl.py: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
