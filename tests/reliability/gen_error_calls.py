#!/usr/bin/env python3
"""Generates the invalid-call sweep of tests/reliability from the Khronos registry.

For every GL 1.5 command miniGL implements (every selected command that the build's
generated stubs.cpp does not stub), it writes calls that GL 1.5 rejects or that probe
an argument's edge:

  * each GLenum parameter replaced by values outside its registry group (an undefined
    value, 0xFFFFFFFF, and enums of GL 1.5 from other groups), the other arguments
    valid;
  * each size parameter (GLsizei, and GLint/GLsizeiptr parameters named like sizes)
    negative, and huge where the command does not then read or write that much client
    memory;
  * the command between glBegin and glEnd, for every command § 2.6.3 does not allow
    there.

The output is C++ compiled twice (against miniGL's and Mesa's headers) by
mgl_add_scenes; error_sweep.hpp supplies CASE(), the scratch memory and the state
snapshot that each case is judged by. Only the standard library is needed.

  gen_error_calls.py --xml gl.xml --stubs build/generated/stubs.cpp --out sweep.cpp
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "gen"))
import gen_gl  # noqa: E402  (the registry model of the header generator)

# § 2.6.3: the only commands allowed between Begin and End.
ALLOWED_IN_BEGIN_END = re.compile(
    r"^gl(Vertex|Color|SecondaryColor|Index|Normal|TexCoord|MultiTexCoord|FogCoord|EvalCoord|EvalPoint|"
    r"ArrayElement|Material|EdgeFlag|CallList|CallLists|End|GetError)")

# Commands left out of the generated cases, with the reason.
SKIP = {
    "glBegin": "opens the primitive the between-Begin-End cases rely on (hand-written cases cover it)",
    "glEnd": "closes it (hand-written cases)",
    "glNewList": "opens a list that would swallow the following cases (hand-written cases cover it)",
    "glEndList": "hand-written cases",
    "glGetError": "is the probe itself",
    "glFinish": "no arguments to get wrong; inside Begin/End covered by the generic case",
}
NO_BEGIN_END_CASE = {"glBegin", "glEnd", "glNewList", "glEndList", "glGetError"}

# Commands that read or write as much client memory as a size argument says: a huge
# size there is not an error for GL, it is a buffer overrun in the test. The ARB/EXT
# aliases (glPrioritizeTexturesEXT, ...) read as much as their core commands.
NO_HUGE = re.compile(
    r"^gl(CallLists|GenLists|ReadPixels|DrawPixels|CopyPixels|Bitmap|Gen\w+|Delete\w+|AreTexturesResident|"
    r"PrioritizeTextures|Draw\w+|MultiDraw\w+|BufferData|BufferSubData|GetBufferSubData|SelectBuffer|"
    r"FeedbackBuffer|Map[12][fd]|GetMap\w+|PixelMap\w+|GetPixelMap\w+|\w+Pointer|InterleavedArrays|"
    r"LockArraysEXT|TexImage\w+|TexSubImage\w+|CompressedTex\w+|CopyTex\w+|GetTexImage)(ARB|EXT)?$")
SIZE_NAMES = {"width", "height", "depth", "size", "stride", "count", "n", "range", "mapsize", "order",
              "uorder", "vorder", "ustride", "vstride", "drawcount", "primcount", "instancecount"}

# Valid arguments for commands whose registry groups do not pin one down, so that the
# one wrong argument of a case is the only thing wrong with it.
VALID = {
    "glTexImage1D": ["GL_TEXTURE_1D", "0", "GL_RGBA", "1", "0", "GL_RGBA", "GL_UNSIGNED_BYTE", "scratch()"],
    "glTexImage2D": ["GL_TEXTURE_2D", "0", "GL_RGBA", "1", "1", "0", "GL_RGBA", "GL_UNSIGNED_BYTE", "scratch()"],
    "glReadPixels": ["0", "0", "1", "1", "GL_RGBA", "GL_UNSIGNED_BYTE", "scratch()"],
    "glDrawPixels": ["1", "1", "GL_RGBA", "GL_UNSIGNED_BYTE", "scratch()"],
    "glCopyPixels": ["0", "0", "1", "1", "GL_COLOR"],
    "glDrawArrays": ["GL_POINTS", "0", "1"],
    "glDrawElements": ["GL_POINTS", "1", "GL_UNSIGNED_BYTE", "scratch()"],
    "glDrawRangeElements": ["GL_POINTS", "0", "0", "1", "GL_UNSIGNED_BYTE", "scratch()"],
    "glMultiDrawArrays": ["GL_POINTS", "(const GLint*)scratch()", "(const GLsizei*)scratch()", "1"],
    "glMultiDrawElements": ["GL_POINTS", "(const GLsizei*)scratch()", "GL_UNSIGNED_BYTE",
                            "(const void* const*)scratch_pointers()", "1"],
    "glVertexPointer": ["3", "GL_FLOAT", "0", "scratch()"],
    "glColorPointer": ["4", "GL_FLOAT", "0", "scratch()"],
    "glSecondaryColorPointer": ["3", "GL_FLOAT", "0", "scratch()"],
    "glTexCoordPointer": ["2", "GL_FLOAT", "0", "scratch()"],
    "glNormalPointer": ["GL_FLOAT", "0", "scratch()"],
    "glFogCoordPointer": ["GL_FLOAT", "0", "scratch()"],
    "glIndexPointer": ["GL_FLOAT", "0", "scratch()"],
    "glInterleavedArrays": ["GL_V3F", "0", "scratch()"],
    "glCallLists": ["1", "GL_UNSIGNED_BYTE", "scratch()"],
    "glBufferData": ["GL_ARRAY_BUFFER", "16", "scratch()", "GL_STATIC_DRAW"],
    "glBufferSubData": ["GL_ARRAY_BUFFER", "0", "4", "scratch()"],
    "glGetBufferSubData": ["GL_ARRAY_BUFFER", "0", "4", "scratch()"],
    "glMapBuffer": ["GL_ARRAY_BUFFER", "GL_READ_ONLY"],
    "glLockArraysEXT": ["0", "1"],
    "glDrawArraysInstancedARB": ["GL_POINTS", "0", "1", "1"],
    "glDrawElementsInstancedARB": ["GL_POINTS", "1", "GL_UNSIGNED_BYTE", "scratch()", "1"],
    "glPolygonMode": ["GL_FRONT_AND_BACK", "GL_FILL"],
    "glColorMaterial": ["GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE"],
    "glBlendFunc": ["GL_ONE", "GL_ZERO"],
    "glBlendFuncSeparate": ["GL_ONE", "GL_ZERO", "GL_ONE", "GL_ZERO"],
    "glBlendEquation": ["GL_FUNC_ADD"],
    "glBlendEquationSeparateEXT": ["GL_FUNC_ADD", "GL_FUNC_ADD"],
    "glHint": ["GL_PERSPECTIVE_CORRECTION_HINT", "GL_NICEST"],
    "glPixelStorei": ["GL_PACK_ALIGNMENT", "4"],
    "glPixelStoref": ["GL_PACK_ALIGNMENT", "4"],
    "glGetPointerv": ["GL_VERTEX_ARRAY_POINTER", "(void**)scratch()"],
    "glEnableClientState": ["GL_VERTEX_ARRAY"],
    "glDisableClientState": ["GL_VERTEX_ARRAY"],
    "glMatrixMode": ["GL_MODELVIEW"],
    "glShadeModel": ["GL_SMOOTH"],
    "glFrontFace": ["GL_CCW"],
    "glCullFace": ["GL_BACK"],
    "glDepthFunc": ["GL_LESS"],
    "glClipPlane": ["GL_CLIP_PLANE0", "(const GLdouble*)scratch()"],
    "glGetClipPlane": ["GL_CLIP_PLANE0", "(GLdouble*)scratch()"],
    "glBindTexture": ["GL_TEXTURE_2D", "0"],
    "glBindBuffer": ["GL_ARRAY_BUFFER", "0"],
    "glGetBufferParameteriv": ["GL_ARRAY_BUFFER", "GL_BUFFER_SIZE", "(GLint*)scratch()"],
    "glGetBufferPointerv": ["GL_ARRAY_BUFFER", "GL_BUFFER_MAP_POINTER", "(void**)scratch()"],
    "glUnmapBuffer": ["GL_ARRAY_BUFFER"],
    "glClientActiveTexture": ["GL_TEXTURE0"],
    "glActiveTexture": ["GL_TEXTURE0"],
    "glGetString": ["GL_VENDOR"],
    "glEnable": ["GL_DITHER"],
    "glDisable": ["GL_DITHER"],
    "glIsEnabled": ["GL_DITHER"],
    "glClear": ["GL_COLOR_BUFFER_BIT"],
    "glPushAttrib": ["GL_CURRENT_BIT"],
    "glPushClientAttrib": ["GL_CLIENT_PIXEL_STORE_BIT"],
    "glNewList": ["1", "GL_COMPILE"],
}
# Group-free enum parameters: the first value of GL 1.5 that is valid there.
VALID_BY_GROUP = {
    "LightName": "GL_LIGHT0", "MaterialFace": "GL_FRONT", "LightModelParameter": "GL_LIGHT_MODEL_TWO_SIDE",
    "LightParameter": "GL_SPOT_EXPONENT", "MaterialParameter": "GL_SHININESS", "GetPName": "GL_LINE_WIDTH",
    "EnableCap": "GL_DITHER", "BufferTargetARB": "GL_ARRAY_BUFFER", "ListMode": "GL_COMPILE",
    "ListNameType": "GL_UNSIGNED_BYTE", "PrimitiveType": "GL_POINTS", "FogParameter": "GL_FOG_DENSITY",
    "FogPName": "GL_FOG_DENSITY", "TextureUnit": "GL_TEXTURE0", "StencilFunction": "GL_ALWAYS",
    "DepthFunction": "GL_LESS", "AlphaFunction": "GL_ALWAYS", "LogicOp": "GL_COPY", "StencilOp": "GL_KEEP",
    "StencilFaceDirection": "GL_FRONT_AND_BACK", "TriangleFace": "GL_FRONT_AND_BACK",
    "MatrixMode": "GL_MODELVIEW", "TextureTarget": "GL_TEXTURE_2D", "PixelFormat": "GL_RGBA",
    "PixelType": "GL_UNSIGNED_BYTE", "HintTarget": "GL_PERSPECTIVE_CORRECTION_HINT", "HintMode": "GL_NICEST",
    "ReadBufferMode": "GL_FRONT", "DrawBufferMode": "GL_FRONT", "ColorMaterialParameter": "GL_DIFFUSE",
    "PolygonMode": "GL_FILL", "ShadingModel": "GL_SMOOTH", "FrontFaceDirection": "GL_CCW",
    "CullFaceMode": "GL_BACK", "ClipPlaneName": "GL_CLIP_PLANE0", "BlendingFactor": "GL_ONE",
    "BlendEquationModeEXT": "GL_FUNC_ADD", "PixelStoreParameter": "GL_PACK_ALIGNMENT",
    "VertexPointerType": "GL_FLOAT", "NormalPointerType": "GL_FLOAT", "ColorPointerType": "GL_FLOAT",
    "TexCoordPointerType": "GL_FLOAT", "DrawElementsType": "GL_UNSIGNED_BYTE",
    "BufferUsageARB": "GL_STATIC_DRAW", "BufferAccessARB": "GL_READ_ONLY",
    "BufferPNameARB": "GL_BUFFER_SIZE", "BufferPointerNameARB": "GL_BUFFER_MAP_POINTER",
    "InterleavedArrayFormat": "GL_V3F", "StringName": "GL_VENDOR", "RenderingMode": "GL_RENDER",
    "TextureEnvTarget": "GL_TEXTURE_ENV", "TextureEnvParameter": "GL_TEXTURE_ENV_MODE",
    "TextureCoordName": "GL_S", "TextureGenParameter": "GL_TEXTURE_GEN_MODE",
    "TextureParameterName": "GL_TEXTURE_MIN_FILTER", "GetTextureParameter": "GL_TEXTURE_MIN_FILTER",
    "MapTarget": "GL_MAP1_VERTEX_3", "PixelMap": "GL_PIXEL_MAP_I_TO_I", "PixelTransferParameter": "GL_RED_SCALE",
    "AccumOp": "GL_ACCUM", "PixelCopyType": "GL_COLOR", "VertexArrayPNameAPPLE": "GL_VERTEX_ARRAY",
    "EnableCapClient": "GL_VERTEX_ARRAY", "QueryTarget": "GL_SAMPLES_PASSED",
    "GetPointervPName": "GL_VERTEX_ARRAY_POINTER", "FeedBackToken": "GL_POINT_TOKEN",
    "FeedbackType": "GL_2D", "ColorPointerType_": "GL_FLOAT",
}
BAD_UNDEFINED = ["0x7FFF", "0xFFFFFFFFu"]
N_OTHER_GROUP = 20  # wrong-group enums per enum parameter


def load_stubbed(path):
    with open(path, encoding="utf-8") as f:
        return set(re.findall(r'unimplemented\("(gl\w+)"\)', f.read()))


def param_groups(root):
    """command -> [(name, group, ptype text)] straight from gl.xml (gen_gl drops groups)."""
    out = {}
    for c in root.iterfind("commands/command"):
        name = c.find("proto").findtext("name")
        if name in out:
            continue
        ps = []
        for p in c.findall("param"):
            if p.get("api") not in (None, "gl"):
                continue
            ps.append((p.findtext("name"), p.get("group") or "", p.get("len") or ""))
        out[name] = ps
    return out


def enum_groups(root, selected_enums):
    groups = {}
    for e in root.iterfind("enums/enum"):
        name = e.get("name")
        if name not in selected_enums:
            continue
        for g in (e.get("group") or "").split(","):
            if g:
                groups.setdefault(g, []).append(name)
    return groups


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--xml", required=True)
    ap.add_argument("--stubs", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--extension", action="append", default=[])
    args = ap.parse_args(argv)

    reg = gen_gl.Registry(args.xml)
    sections = reg.select(args.extension)
    commands = [c for s in sections for c in s.commands]
    selected_enums = [e for s in sections for e in s.enums]
    enum_values = {e: int(reg.enums[e].value.rstrip("uUlL"), 0) for e in selected_enums}
    stubbed = load_stubbed(args.stubs)
    # An alias (glBeginQueryARB) forwards to its core command: it is as implemented as
    # that command is, and a stub's alias answers GL_INVALID_OPERATION like the stub.
    implemented = [c for c in commands if c not in stubbed and (reg.alias_target(c) or c) not in stubbed]
    core = {c for s in sections if s.name.startswith("GL_VERSION_") for c in s.commands}
    # GL_ARB_imaging's commands are declared by Mesa's gl.h (which defines GL_ARB_imaging,
    # so its glext.h declares no PFN types for them) and exported by libOSMesa: called
    # directly, like the core commands.
    core |= {c for s in sections if s.name == "GL_ARB_imaging" for c in s.commands}
    pgroups = param_groups(reg.root)
    groups = enum_groups(reg.root, set(selected_enums))
    # Distinct-valued enums, for the wrong-group picks.
    by_value = {}
    for e in selected_enums:
        by_value.setdefault(enum_values[e], e)
    distinct = sorted(by_value.values(), key=lambda e: enum_values[e])
    for bad in BAD_UNDEFINED:
        assert int(bad.rstrip("u"), 0) not in enum_values, bad

    def valid_enum(group):
        if group in VALID_BY_GROUP:
            return VALID_BY_GROUP[group]
        members = groups.get(group)
        return members[0] if members else "GL_DITHER"

    def default_arg(cmd, i, param, group):
        ptype = " ".join(param.ptypes)
        t = param.type_text
        if "*" in t:
            base = t.replace("const", "").replace("*", "").strip()
            # scratch() is zeroed, aligned and large; a cast keeps every pointer type happy.
            stars = t.count("*")
            if stars == 2:
                return f"({t})scratch_pointers()"
            return f"({t})scratch()"
        if "GLenum" in ptype:
            return valid_enum(group)
        if "GLbitfield" in ptype:
            members = groups.get(group)
            return members[0] if members else "0"
        if "GLboolean" in ptype:
            return "GL_TRUE"
        if "GLfloat" in ptype or "GLdouble" in ptype or "GLclamp" in ptype:
            return f"{i + 1}.0"
        return f"{i + 1}"

    cases = []  # (label, begin_end, code)
    n_enum = n_size = n_be = 0
    for name in implemented:
        if name in SKIP:
            continue
        cmd = reg.commands[name]
        ps = pgroups[name]
        args_valid = VALID.get(name) or [default_arg(cmd, i, p, ps[i][1]) for i, p in enumerate(cmd.params)]
        if len(args_valid) != len(cmd.params):
            raise SystemExit(f"VALID[{name}] has {len(args_valid)} arguments, the registry {len(cmd.params)}")

        def call(a):
            # libOSMesa exports the core commands only: extensions through the proc address.
            fn = name if name in core else f'proc<{cmd.pfn_name}>("{name}")'
            return f"{fn}({', '.join(a)})"

        def label(a):
            return f"{name}({', '.join(a)})"

        for i, p in enumerate(cmd.params):
            pname, group, _ = ps[i]
            ptype = " ".join(p.ptypes)
            if "*" in p.type_text:
                continue
            if ptype == "GLenum":
                members = set(groups.get(group, []))
                member_values = {enum_values[m] for m in members}
                others = [e for e in distinct if enum_values[e] not in member_values
                          and enum_values[e] > 1 and e not in ("GL_TRUE",)]
                step = max(1, len(others) // N_OTHER_GROUP)
                picks = BAD_UNDEFINED + others[step // 2::step][:N_OTHER_GROUP]
                for bad in picks:
                    a = list(args_valid)
                    a[i] = bad if bad.startswith("0x") else bad
                    cases.append((label(a), False, call(a)))
                    n_enum += 1
            elif ptype in ("GLsizei", "GLint", "GLsizeiptr", "GLsizeiptrARB") and (
                    ptype == "GLsizei" or pname in SIZE_NAMES):
                values = ["-1", "-2147483647 - 1" if ptype != "GLsizeiptr" else "-1"]
                if not NO_HUGE.match(name):
                    values.append("0x7FFFFFFF")
                for v in dict.fromkeys(values):
                    a = list(args_valid)
                    a[i] = f"({ptype})({v})"
                    cases.append((label(a), False, call(a)))
                    n_size += 1
        if not ALLOWED_IN_BEGIN_END.match(name) and name not in NO_BEGIN_END_CASE:
            cases.append((f"{label(args_valid)} between glBegin and glEnd", True, call(args_valid)))
            n_be += 1

    w = []
    w.append("// Generated by tests/reliability/gen_error_calls.py from gl.xml; do not edit.")
    w.append(f"// {len(implemented)} implemented commands: {n_enum} bad-enum cases, {n_size} size cases, "
             f"{n_be} between-Begin-End cases.")
    w.append("#define GL_GLEXT_PROTOTYPES 1")
    w.append("#include <GL/gl.h>")
    w.append('#include "error_sweep.hpp"')
    w.append("#include <cstring>")
    w.append("namespace mgl::reltest::MGL_SCENE_SIDE {")
    w.append("void generated_cases(Sweep& s) {")
    for label, be, code in cases:
        esc = label.replace("\\", "\\\\").replace('"', '\\"')
        w.append(f'  s.run("{esc}", {"true" if be else "false"}, [] {{ (void){code}; }});')
    w.append("}")
    # The queryable state a case must leave unchanged: every GL 1.5 glGet name, every
    # capability, every light and material parameter, through the getters miniGL has.
    def table(var, group, getter, extra=(), exclude=()):
        names = [e for e in list(extra) + groups.get(group, []) if e in enum_values and e not in exclude]
        names = list(dict.fromkeys(names)) if getter not in stubbed else []
        w.append(f"const NamedEnum {var}[] = {{")
        for e in names:
            w.append(f'    {{"{e}", {e}}},')
        w.append('    {nullptr, 0}};')
    table("kGetPNames", "GetPName", "glGetDoublev")
    table("kEnableCaps", "EnableCap", "glIsEnabled")
    table("kLightParams", "LightParameter", "glGetLightfv", extra=("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"))
    table("kMaterialParams", "MaterialParameter", "glGetMaterialfv", exclude=("GL_AMBIENT_AND_DIFFUSE",))
    w.append("bool implemented(const char* gl_name) {")
    w.append("  static const char* const names[] = {")
    for c in sorted(implemented):
        w.append(f'      "{c}",')
    w.append("  };")
    w.append("  for (const char* n : names)")
    w.append("    if (std::strcmp(n, gl_name) == 0) return true;")
    w.append("  return false;")
    w.append("}")
    w.append(f"int generated_case_count() {{ return {len(cases)}; }}")
    w.append("}  // namespace mgl::reltest::MGL_SCENE_SIDE")
    text = "\n".join(w) + "\n"
    gen_gl.write_if_changed(args.out, text)
    print(f"gen_error_calls.py: {len(implemented)} implemented commands, {len(cases)} cases "
          f"({n_enum} bad enums, {n_size} sizes, {n_be} between Begin/End)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
