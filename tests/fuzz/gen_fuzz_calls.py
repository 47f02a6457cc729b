#!/usr/bin/env python3
"""Generates the fuzzers' command table from the Khronos registry.

Every GL 1.5 command miniGL implements (the build's stubs.cpp names the others) gets a
function that reads its arguments from the fuzz input (tests/fuzz/fuzz_stream.hpp,
class Input) by the registry's types and groups: enums mostly from the parameter's
group, sometimes any value; integers small, negative or huge; reals including NaN,
infinities and 1e30; pointers into the guarded scratch memory. Arguments that tell the
GL how much client memory to read or write are bounded by the command's class (see
Input::size), so every read the GL may legitimately make stays inside the scratch
memory and any read outside it is a bug.

  gen_fuzz_calls.py --xml gl.xml --stubs build/generated/stubs.cpp --out fuzz_calls.cpp
"""
import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "gen"))
sys.path.insert(0, os.path.join(HERE, "..", "reliability"))
import gen_gl  # noqa: E402
from gen_error_calls import load_stubbed, param_groups, enum_groups  # noqa: E402

# The harness makes these itself (fuzz_stream.cpp), with bounds the registry cannot
# express: list recursion, buffer bindings that later pointers depend on, pixel storage.
HAND_WRITTEN = {"glCallList", "glCallLists", "glNewList", "glBindBuffer", "glPixelStorei", "glPixelStoref",
                "glBufferData", "glBufferSubData", "glMapBuffer", "glGetError", "glInterleavedArrays",
                "glDrawElements", "glDrawRangeElements", "glMultiDrawElements", "glDrawElementsInstancedARB",
                "glMultiDrawArrays"}
# Commands that read or write client memory in proportion to a size argument: those
# arguments are bounded (Input::size(kSized)) and their pointers point at the start of
# the scratch memory; their ARB/EXT aliases read as much.
SIZED = re.compile(r"^gl(ArrayElement|ReadPixels|DrawPixels|Bitmap|Gen\w+|Delete\w+|AreTexturesResident|PrioritizeTextures|"
                   r"Draw\w+|GetBufferSubData|SelectBuffer|FeedbackBuffer|Map[12][fd]|GetMap\w+|PixelMap\w+|"
                   r"GetPixelMap\w+|\w+Pointer|LockArraysEXT|TexImage\w+|TexSubImage\w+|CopyTex\w+|"
                   r"GetTexImage|CompressedTex\w+|GetCompressedTexImage|PolygonStipple|GetPolygonStipple)(ARB|EXT)?$")
# Calls Mesa 22.3.6 aborts on, left out of the differential fuzzer's stream (the miniGL
# fuzzer makes them): a condition on the decoded arguments a0, a1, ...
MESA_ABORTS = {
    # "Unexpected format 0x1900 in renderbuffer_exists" (tests/api/spec_test.cpp)
    "glReadPixels": "a4 == GL_COLOR_INDEX",
    # Not an abort, a departure that would spread: Mesa accepts units past
    # GL_MAX_TEXTURE_UNITS (GL 1.5 § 2.7: INVALID_ENUM) and then ignores the texture
    # environment, texgen and matrix calls of the whole stream.
    "glActiveTexture": "a0 >= GL_TEXTURE0 + 8 && a0 <= GL_TEXTURE0 + 127",
    "glActiveTextureARB": "a0 >= GL_TEXTURE0 + 8 && a0 <= GL_TEXTURE0 + 127",
    "glClientActiveTexture": "a0 >= GL_TEXTURE0 + 8 && a0 <= GL_TEXTURE0 + 127",
    "glClientActiveTextureARB": "a0 >= GL_TEXTURE0 + 8 && a0 <= GL_TEXTURE0 + 127",
    # Mesa 22.3.6's display-list compiler (vbo_save_api.c, upgrade_vertex) writes past
    # its vertex store when a primitive compiled with vertices in it gains a second new
    # attribute (glNewList; glBegin; glVertex; glSecondaryColor3dv; glMultiTexCoord1i:
    # AddressSanitizer, heap-buffer-overflow in libOSMesa, found by minigl_fuzz_diff
    # -seed=1 at 1,138 executions). The differential stream compiles no glBegin.
    "glBegin": "in.maybe_compiling",
}
# Mesa 22.3.6 reads and writes outside its arrays for glMultiTexCoord with a unit past
# GL_MAX_TEXTURE_UNITS (AddressSanitizer: heap-buffer-overflow in libOSMesa, found by CI's
# bounded differential run); GL 1.5 § 2.7 leaves that call undefined.
for _n in (1, 2, 3, 4):
    for _t in "sifd":
        for _v in ("", "v"):
            for _suffix in ("", "ARB"):
                MESA_ABORTS[f"glMultiTexCoord{_n}{_t}{_v}{_suffix}"] = "a0 >= GL_TEXTURE0 + 8"
NAME_PARAMS = {"list", "texture", "buffer", "id", "name"}


def cxx_type(param):
    return param.type_text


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
    core = {c for s in sections if s.name.startswith("GL_VERSION_") for c in s.commands}
    # GL_ARB_imaging's commands are declared by Mesa's gl.h (which defines GL_ARB_imaging,
    # so its glext.h declares no PFN types for them) and exported by libOSMesa: called
    # directly, like the core commands (as tests/reliability/gen_error_calls.py does).
    core |= {c for s in sections if s.name == "GL_ARB_imaging" for c in s.commands}
    selected_enums = [e for s in sections for e in s.enums]
    stubbed = load_stubbed(args.stubs)
    # An ARB/EXT alias forwards to its core command: generated only when that command is
    # implemented and not hand-written (glMultiDrawElementsEXT's pointer array needs the
    # hand-written bounds as much as glMultiDrawElements's).
    def core_of(c):
        return reg.alias_target(c) or c
    implemented = [c for c in commands if c not in stubbed and c not in HAND_WRITTEN
                   and core_of(c) not in stubbed and core_of(c) not in HAND_WRITTEN]
    pgroups = param_groups(reg.root)
    groups = enum_groups(reg.root, set(selected_enums))

    used_groups = {}
    w = ["// Generated by tests/fuzz/gen_fuzz_calls.py from gl.xml; do not edit.",
         "#define GL_GLEXT_PROTOTYPES 1", "#include <GL/gl.h>", "#include <GL/osmesa.h>",
         '#include "fuzz_stream.hpp"', "", "namespace mgl::fuzz::MGL_SCENE_SIDE {", "",
         "// libOSMesa exports the core commands only: extensions through the proc address.",
         "template <typename Fn>", "Fn proc(const char* gl_name) {",
         "  return reinterpret_cast<Fn>(OSMesaGetProcAddress(gl_name));", "}", ""]
    body = []
    for name in implemented:
        cmd = reg.commands[name]
        ps = pgroups[name]
        sized = bool(SIZED.match(name))
        argexprs = []
        for i, p in enumerate(cmd.params):
            pname, group, _ = ps[i]
            ptype = " ".join(p.ptypes)
            t = cxx_type(p)
            if "*" in t:
                if t.count("*") == 2:
                    argexprs.append(f"({t})in.pointer_array()")
                elif "const" in t:
                    argexprs.append(f"({t})in.pointer({'kSized' if sized else 'kFixed'})")
                else:
                    # What the GL writes goes elsewhere: the two sides may write different
                    # answers, and later calls must read the same input on both.
                    argexprs.append(f"({t})in.out_pointer({'kSized' if sized else 'kFixed'})")
            elif ptype == "GLenum":
                if group in groups:
                    used_groups[group] = groups[group]
                    argexprs.append(f"in.enumerant(kGroup_{group}, sizeof kGroup_{group} / sizeof(GLenum))")
                else:
                    argexprs.append("in.enumerant(nullptr, 0)")
            elif ptype == "GLbitfield":
                argexprs.append("in.bits()")
            elif ptype == "GLboolean":
                argexprs.append("in.boolean()")
            elif ptype in ("GLfloat", "GLdouble", "GLclampf", "GLclampd"):
                argexprs.append(f"({ptype})in.real()")
            elif ptype in ("GLintptr", "GLsizeiptr", "GLintptrARB", "GLsizeiptrARB"):
                argexprs.append(f"({ptype})in.size(kSized)")
            elif pname in NAME_PARAMS:
                argexprs.append(f"({ptype})in.object_name()")
            elif ptype in ("GLsizei",) or sized:
                argexprs.append(f"({ptype})in.size({'kSized' if sized else 'kAny'})")
            else:
                argexprs.append(f"({ptype})in.integer()")
        fn = name if name in core else f'proc<{cmd.pfn_name}>("{name}")'
        # Arguments are read into locals first: C++ leaves the order of evaluation of
        # function arguments unspecified, and both compilations must decode alike.
        locals_ = "".join(f"    auto a{i} = {e};\n" for i, e in enumerate(argexprs))
        call_args = ", ".join(f"a{i}" for i in range(len(argexprs)))
        if name in MESA_ABORTS:
            locals_ += f"    if (in.differential && ({MESA_ABORTS[name]})) return;\n"
        body.append(f'  {{"{name}", [](Input& in) {{\n{locals_}    trace_call("{name}", {call_args});\n'
                    f'    (void){fn}({call_args});\n  }}}},')
        if not argexprs:
            body[-1] = f'  {{"{name}", [](Input&) {{ trace_call("{name}"); (void){fn}(); }}}},'
    for g, members in sorted(used_groups.items()):
        w.append(f"const GLenum kGroup_{g}[] = {{{', '.join(members)}}};")
    w.append("")
    w.append("extern const Command kCommands[];")
    w.append("extern const int kCommandCount;")
    w.append("const Command kCommands[] = {")
    w.extend(body)
    w.append("};")
    w.append("const int kCommandCount = sizeof kCommands / sizeof kCommands[0];")
    w.append("")
    w.append("}  // namespace mgl::fuzz::MGL_SCENE_SIDE")
    gen_gl.write_if_changed(args.out, "\n".join(w) + "\n")
    print(f"gen_fuzz_calls.py: {len(implemented)} generated commands (+{len(HAND_WRITTEN)} hand-written)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
