// Fixed-function OpenGL 2.1 drawn through WebGL 2 (GLSL ES 3.00), written from the
// specification: per-vertex lighting (§2.14.1) for flat and Gouraud shading, flat shading
// from the provoking vertex (§2.14.7), colour clamping, and fog (§3.10) from an interpolated
// fog coordinate with the factor computed per fragment; plus a per-fragment ("phong") variant
// that interpolates the eye-space normal and position and lights every fragment.
//
// It draws a draw list (tests/webgl/drawlist.h: model-space geometry, the modelview and
// projection an application would load, eye-space lights, materials, scene state) into a
// framebuffer object with an RGBA8 colour and a 24-bit depth renderbuffer (depth test LESS,
// cleared to 1), culling back faces unless the material is double-sided, counter-clockwise
// front faces, no antialiasing, no dithering, and reads it back with readPixels (bottom row
// first, as GL's window rows).
//
// What it does not do: textures, lines, points, clip planes; more lights than the uniform
// storage holds (the shaders are compiled per draw list with its light count). It is a
// classic script (not a module), so the page also works from file:// URLs.
'use strict';

(function () {
  const FORMAT = 'shadelab-webgl-drawlist', VERSION = 1;

  // ---- the shaders ----

  // Shared by both stages: the lighting model of §2.14.1 (equations 2.1 to 2.5).
  const LIGHTING_GLSL = `
struct Light {
  vec4 position;       // GL_POSITION in eye coordinates
  vec3 spotDirection;  // GL_SPOT_DIRECTION in eye coordinates
  vec3 ambient, diffuse, specular;
  vec3 attenuation;    // k0, k1, k2
  float spotExponent;
  float spotCutoff;    // degrees; 180 is no spot
  float spotCosCutoff;
};
struct Material { vec3 ambient, diffuse, specular, emission; float shininess; };
#if NUM_LIGHTS > 0
uniform Light uLights[NUM_LIGHTS];
#endif
uniform Material uFront, uBack;
uniform int uColorMaterialFront, uColorMaterialBack;  // 0 none, 1 ambient, 2 diffuse, 3 specular, 4 emission, 5 both
uniform vec3 uLightModelAmbient;

// x^e of the lighting equations, with x^0 = 1 (also for x = 0) and a negative x counting as 0;
// GLSL leaves pow(0, 0) and pow of a negative base undefined.
float glPower(float x, float e) {
  if (e == 0.0) return 1.0;
  if (x <= 0.0) return 0.0;
  return pow(x, e);
}

vec3 unitOrZero(vec3 v) {
  float l2 = dot(v, v);
  return l2 > 0.0 ? v * inversesqrt(l2) : vec3(0.0);
}

// GL_COLOR_MATERIAL (§2.14.3): the current colour replaces the tracked material colours.
Material tracking(Material m, int mode, vec3 color) {
  if (mode == 1 || mode == 5) m.ambient = color;
  if (mode == 2 || mode == 5) m.diffuse = color;
  if (mode == 3) m.specular = color;
  if (mode == 4) m.emission = color;
  return m;
}

// The colour at eye-space point V with normal n (as given: unit only when normalised), clamped.
vec3 lit(Material m, vec3 V, vec3 n) {
  vec3 c = m.emission + m.ambient * uLightModelAmbient;
#if LOCAL_VIEWER
  vec3 toEye = unitOrZero(-V);
#else
  vec3 toEye = vec3(0.0, 0.0, 1.0);
#endif
#if NUM_LIGHTS > 0
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 VP;
    float att = 1.0;
    if (uLights[i].position.w != 0.0) {
      vec3 d = uLights[i].position.xyz / uLights[i].position.w - V;
      float dist = length(d);
      VP = unitOrZero(d);
      vec3 k = uLights[i].attenuation;
      att = 1.0 / (k.x + k.y * dist + k.z * dist * dist);
    } else {
      VP = unitOrZero(uLights[i].position.xyz);
    }
    float spot = 1.0;
    if (uLights[i].spotCutoff != 180.0) {
      float cosAngle = dot(-VP, uLights[i].spotDirection);
      spot = cosAngle >= uLights[i].spotCosCutoff ? glPower(cosAngle, uLights[i].spotExponent) : 0.0;
    }
    float nDotVP = dot(n, VP);
    vec3 term = m.ambient * uLights[i].ambient + max(nDotVP, 0.0) * (m.diffuse * uLights[i].diffuse);
    if (nDotVP > 0.0) {
#if PHONG_SPECULAR
      float base = dot(2.0 * nDotVP * n - VP, toEye);  // reflection vector (Phong 1975)
#else
      float base = dot(n, unitOrZero(VP + toEye));     // half vector (GL)
#endif
      term += glPower(base, m.shininess) * (m.specular * uLights[i].specular);
    }
    c += (att * spot) * term;
  }
#endif
  return clamp(c, 0.0, 1.0);
}
`;

  const FOG_GLSL = `
uniform vec3 uFogColor;
uniform float uFogStart, uFogEnd, uFogDensity, uFogNear, uFogFar, uFogNearScale, uFogFarScale;
float fogFactor(float c) {
  float f = 1.0;
#if FOG_MODE == 1
  f = (uFogEnd - c) / (uFogEnd - uFogStart);
#elif FOG_MODE == 2
  f = exp(-uFogDensity * c);
#elif FOG_MODE == 3
  float dc = uFogDensity * c;
  f = exp(-(dc * dc));
#elif FOG_MODE == 4
  if (c <= uFogNear) f = uFogNearScale;
  else if (c >= uFogFar) f = uFogFarScale;
  else f = uFogNearScale + (uFogFarScale - uFogNearScale) * ((c - uFogNear) / (uFogFar - uFogNear));
#endif
  return clamp(f, 0.0, 1.0);
}
float fogCoordinate(vec3 pEye) {
#if FOG_RADIAL
  return length(pEye);
#else
  return abs(pEye.z);
#endif
}
`;

  const VERTEX_GLSL = `
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;  // the vertex colour, or the current colour
uniform mat4 uModelview, uProjection;
uniform mat3 uNormalMatrix;           // inverse transpose of the modelview's upper 3x3 (§2.11.3)
#if PER_FRAGMENT
out vec3 vPositionEye, vNormalEye, vColor;
#else
INTERPOLATION out vec3 vFront;
#if LIGHTING && TWO_SIDE
INTERPOLATION out vec3 vBack;
#endif
#if FOG_MODE
out float vFogCoordinate;
#endif
#endif
void main() {
  vec4 pEye = uModelview * vec4(aPosition, 1.0);
  gl_Position = uProjection * pEye;
  vec3 V = pEye.xyz / pEye.w;
  vec3 n = uNormalMatrix * aNormal;
#if NORMALIZE
  n = unitOrZero(n);
#endif
#if PER_FRAGMENT
  vPositionEye = V;
  vNormalEye = n;
  vColor = aColor.rgb;
#else
#if LIGHTING
  vFront = lit(tracking(uFront, uColorMaterialFront, aColor.rgb), V, n);
#if TWO_SIDE
  vBack = lit(tracking(uBack, uColorMaterialBack, aColor.rgb), V, -n);
#endif
#else
  vFront = clamp(aColor.rgb, 0.0, 1.0);
#endif
#if FOG_MODE
  vFogCoordinate = fogCoordinate(V);
#endif
#endif
}
`;

  const FRAGMENT_GLSL = `
#if PER_FRAGMENT
in vec3 vPositionEye, vNormalEye, vColor;
#else
INTERPOLATION in vec3 vFront;
#if LIGHTING && TWO_SIDE
INTERPOLATION in vec3 vBack;
#endif
#if FOG_MODE
in float vFogCoordinate;
#endif
#endif
out vec4 fragColor;
void main() {
  vec3 color;
#if PER_FRAGMENT
#if LIGHTING
  vec3 n = unitOrZero(vNormalEye);
#if TWO_SIDE
  if (!gl_FrontFacing) color = lit(tracking(uBack, uColorMaterialBack, vColor), vPositionEye, -n);
  else
#endif
  color = lit(tracking(uFront, uColorMaterialFront, vColor), vPositionEye, n);
#else
  color = clamp(vColor, 0.0, 1.0);
#endif
  float c = fogCoordinate(vPositionEye);
#else
  color = vFront;
#if LIGHTING && TWO_SIDE
  if (!gl_FrontFacing) color = vBack;
#endif
#if FOG_MODE
  float c = vFogCoordinate;
#endif
#endif
#if FOG_MODE
  float f = fogFactor(c);
  color = f * color + (1.0 - f) * uFogColor;
#endif
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
`;

  // Diagnostics. 'primid': every fragment writes its triangle's index in the whole draw list
  // (meshes in order, triangles in order, as shadelab's primid AOV), plus one, as 24-bit RGB; 0
  // is the background; same transform, culling and depth test as the colour methods.
  // 'coverage': no depth test, every fragment adds 1/255 to red (additive blending), so red
  // counts the fragments each pixel received (GL 2.1 §3.5.1: a sample on an edge shared by two
  // triangles belongs to exactly one of them).
  const PRIMITIVE_VERTEX_GLSL = `#version 300 es
precision highp float;
precision highp int;
layout(location = 0) in vec3 aPosition;
layout(location = 3) in float aPrimitive;
uniform mat4 uModelview, uProjection;
flat out highp int vPrimitive;
void main() {
  gl_Position = uProjection * (uModelview * vec4(aPosition, 1.0));
  vPrimitive = int(aPrimitive);
}
`;
  const PRIMITIVE_FRAGMENT_GLSL = `#version 300 es
precision highp float;
precision highp int;
flat in highp int vPrimitive;
out vec4 fragColor;
uniform bool uCount;
void main() {
  int id = vPrimitive + 1;
  fragColor = uCount ? vec4(1.0 / 255.0, 0.0, 0.0, 0.0)
                     : vec4(float(id & 255), float((id >> 8) & 255), float((id >> 16) & 255), 255.0) / 255.0;
}
`;

  const FOG_MODES = { none: 0, linear: 1, exp: 2, exp2: 3, depthcue: 4 };
  const COLOR_MATERIAL = { none: 0, ambient: 1, diffuse: 2, specular: 3, emission: 4, ambient_and_diffuse: 5 };

  function header(list, method) {
    const st = list.state;
    const fogMode = FOG_MODES[st.fog.mode];
    if (fogMode === undefined) throw new Error(`unknown fog mode '${st.fog.mode}'`);
    const defines = {
      NUM_LIGHTS: st.lighting ? list.lights.length : 0,
      LIGHTING: st.lighting ? 1 : 0,
      LOCAL_VIEWER: st.localViewer ? 1 : 0,
      TWO_SIDE: st.twoSide ? 1 : 0,
      PHONG_SPECULAR: st.specular === 'phong' ? 1 : 0,
      NORMALIZE: st.normalize ? 1 : 0,
      FOG_MODE: fogMode,
      FOG_RADIAL: st.fog.distance === 'radial' ? 1 : 0,
      PER_FRAGMENT: method === 'phong' ? 1 : 0,
      INTERPOLATION: method === 'flat' ? 'flat' : 'smooth',
    };
    return '#version 300 es\nprecision highp float;\nprecision highp int;\n' +
      Object.entries(defines).map(([k, v]) => `#define ${k} ${v}\n`).join('');
  }

  function compile(gl, type, source) {
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(s);
      gl.deleteShader(s);
      throw new Error(`${type === gl.VERTEX_SHADER ? 'vertex' : 'fragment'} shader: ${log}`);
    }
    return s;
  }

  function program(gl, list, method) {
    const ids = method === 'primid' || method === 'coverage';
    const h = ids ? '' : header(list, method);
    const vs = compile(gl, gl.VERTEX_SHADER, ids ? PRIMITIVE_VERTEX_GLSL : h + LIGHTING_GLSL + FOG_GLSL + VERTEX_GLSL);
    const fs = compile(gl, gl.FRAGMENT_SHADER,
                       ids ? PRIMITIVE_FRAGMENT_GLSL : h + LIGHTING_GLSL + FOG_GLSL + FRAGMENT_GLSL);
    const p = gl.createProgram();
    gl.attachShader(p, vs);
    gl.attachShader(p, fs);
    gl.linkProgram(p);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(p);
      gl.deleteProgram(p);
      throw new Error(`link: ${log}`);
    }
    return p;
  }

  // ---- data ----

  function bytesOf(b64) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return new DataView(bytes.buffer);
  }
  function floats(b64) {
    const v = bytesOf(b64), out = new Float32Array(v.byteLength / 4);
    for (let i = 0; i < out.length; ++i) out[i] = v.getFloat32(4 * i, true);
    return out;
  }
  function uints(b64) {
    const v = bytesOf(b64), out = new Uint32Array(v.byteLength / 4);
    for (let i = 0; i < out.length; ++i) out[i] = v.getUint32(4 * i, true);
    return out;
  }

  // The inverse transpose of the upper 3x3 of a column-major 4x4 (the cofactor matrix over the
  // determinant), column-major, computed in double and handed to GL as float.
  function normalMatrix(m) {
    const a = (r, c) => m[4 * c + r];
    const cof = (r, c) => {
      const rs = [0, 1, 2].filter((x) => x !== r), cs = [0, 1, 2].filter((x) => x !== c);
      const minor = a(rs[0], cs[0]) * a(rs[1], cs[1]) - a(rs[0], cs[1]) * a(rs[1], cs[0]);
      return ((r + c) % 2 ? -1 : 1) * minor;
    };
    const det = a(0, 0) * cof(0, 0) + a(0, 1) * cof(0, 1) + a(0, 2) * cof(0, 2);
    if (!(Math.abs(det) > 0)) throw new Error('the modelview is singular');
    const out = new Float32Array(9);
    for (let c = 0; c < 3; ++c) for (let r = 0; r < 3; ++r) out[3 * c + r] = cof(r, c) / det;
    return out;
  }

  // ---- drawing ----

  let gl = null;
  function context() {
    if (gl && !gl.isContextLost()) return gl;
    const canvas = document.createElement('canvas');
    canvas.width = 1;
    canvas.height = 1;
    gl = canvas.getContext('webgl2', { antialias: false, depth: false, stencil: false, alpha: true,
                                       premultipliedAlpha: false, preserveDrawingBuffer: false });
    if (!gl) throw new Error('this browser gives no WebGL 2 context');
    return gl;
  }

  function info() {
    const g = context();
    const debug = g.getExtension('WEBGL_debug_renderer_info');
    return {
      renderer: g.getParameter(g.RENDERER),
      vendor: g.getParameter(g.VENDOR),
      version: g.getParameter(g.VERSION),
      shadingLanguage: g.getParameter(g.SHADING_LANGUAGE_VERSION),
      unmaskedRenderer: debug ? g.getParameter(debug.UNMASKED_RENDERER_WEBGL) : null,
      unmaskedVendor: debug ? g.getParameter(debug.UNMASKED_VENDOR_WEBGL) : null,
      subpixelBits: g.getParameter(g.SUBPIXEL_BITS),
      depthBits: null,
    };
  }

  function setLightUniforms(g, p, list) {
    const u = (name) => g.getUniformLocation(p, name);
    list.lights.forEach((l, i) => {
      const at = (field) => u(`uLights[${i}].${field}`);
      g.uniform4fv(at('position'), l.position);
      g.uniform3fv(at('spotDirection'), l.spotDirection);
      g.uniform3fv(at('ambient'), l.ambient.slice(0, 3));
      g.uniform3fv(at('diffuse'), l.diffuse.slice(0, 3));
      g.uniform3fv(at('specular'), l.specular.slice(0, 3));
      g.uniform3fv(at('attenuation'), l.attenuation);
      g.uniform1f(at('spotExponent'), l.spotExponent);
      g.uniform1f(at('spotCutoff'), l.spotCutoff);
      g.uniform1f(at('spotCosCutoff'), Math.cos((l.spotCutoff * Math.PI) / 180));
    });
  }

  function setMaterial(g, p, name, face) {
    const u = (field) => g.getUniformLocation(p, `${name}.${field}`);
    g.uniform3fv(u('ambient'), face.ambient.slice(0, 3));
    g.uniform3fv(u('diffuse'), face.diffuse.slice(0, 3));
    g.uniform3fv(u('specular'), face.specular.slice(0, 3));
    g.uniform3fv(u('emission'), face.emission.slice(0, 3));
    g.uniform1f(u('shininess'), face.shininess);
  }

  function buffer(g, target, data) {
    const b = g.createBuffer();
    g.bindBuffer(target, b);
    g.bufferData(target, data, g.STATIC_DRAW);
    return b;
  }

  // Draws `list` with method 'flat', 'gouraud' or 'phong' (or 'primid', 'coverage', the
  // diagnostics above);
  // returns {width, height, depthBits, pixels}: RGBA bytes from readPixels, GL's bottom row
  // first, as base64.
  function draw(list, method) {
    if (list.format !== FORMAT || list.version !== VERSION)
      throw new Error(`not a ${FORMAT} version ${VERSION} draw list`);
    if (!['flat', 'gouraud', 'phong', 'primid', 'coverage'].includes(method))
      throw new Error(`unknown method '${method}'`);
    const g = context();
    const W = list.width, H = list.height, st = list.state;
    const made = { buffers: [], vaos: [] };

    const fb = g.createFramebuffer();
    g.bindFramebuffer(g.FRAMEBUFFER, fb);
    const colour = g.createRenderbuffer();
    g.bindRenderbuffer(g.RENDERBUFFER, colour);
    g.renderbufferStorage(g.RENDERBUFFER, g.RGBA8, W, H);
    g.framebufferRenderbuffer(g.FRAMEBUFFER, g.COLOR_ATTACHMENT0, g.RENDERBUFFER, colour);
    const depth = g.createRenderbuffer();
    g.bindRenderbuffer(g.RENDERBUFFER, depth);
    g.renderbufferStorage(g.RENDERBUFFER, g.DEPTH_COMPONENT24, W, H);
    g.framebufferRenderbuffer(g.FRAMEBUFFER, g.DEPTH_ATTACHMENT, g.RENDERBUFFER, depth);
    const status = g.checkFramebufferStatus(g.FRAMEBUFFER);
    if (status !== g.FRAMEBUFFER_COMPLETE) throw new Error(`framebuffer incomplete (0x${status.toString(16)})`);
    const depthBits = g.getFramebufferAttachmentParameter(g.FRAMEBUFFER, g.DEPTH_ATTACHMENT,
                                                          g.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE);

    g.viewport(0, 0, W, H);
    g.depthRange(0, 1);
    g.disable(g.DITHER);
    g.disable(g.BLEND);
    g.disable(g.SCISSOR_TEST);
    g.disable(g.SAMPLE_ALPHA_TO_COVERAGE);
    g.disable(g.SAMPLE_COVERAGE);
    g.disable(g.POLYGON_OFFSET_FILL);
    g.colorMask(true, true, true, true);
    g.enable(g.DEPTH_TEST);
    g.depthFunc(g.LESS);
    g.depthMask(true);
    g.frontFace(g.CCW);
    g.cullFace(g.BACK);
    g.clearColor(st.background[0], st.background[1], st.background[2], 1);
    g.clearDepth(1);
    g.clear(g.COLOR_BUFFER_BIT | g.DEPTH_BUFFER_BIT);

    const p = program(g, list, method);
    g.useProgram(p);
    const u = (name) => g.getUniformLocation(p, name);
    if (method === 'coverage') {
      g.disable(g.DEPTH_TEST);
      g.enable(g.BLEND);
      g.blendFunc(g.ONE, g.ONE);
      g.clearColor(0, 0, 0, 0);
      g.clear(g.COLOR_BUFFER_BIT);
      g.uniform1i(u('uCount'), 1);
    }
    g.uniformMatrix4fv(u('uProjection'), false, list.clipFromEye);
    g.uniform3fv(u('uLightModelAmbient'), st.lightModelAmbient.slice(0, 3));
    if (st.lighting) setLightUniforms(g, p, list);
    const fog = st.fog;
    g.uniform3fv(u('uFogColor'), fog.color);
    g.uniform1f(u('uFogStart'), fog.start);
    g.uniform1f(u('uFogEnd'), fog.end);
    g.uniform1f(u('uFogDensity'), fog.density);
    g.uniform1f(u('uFogNear'), fog.near);
    g.uniform1f(u('uFogFar'), fog.far);
    g.uniform1f(u('uFogNearScale'), fog.nearScale);
    g.uniform1f(u('uFogFarScale'), fog.farScale);

    let firstTriangle = 0;
    for (const mesh of list.meshes) {
      if (mesh.doubleSided) g.disable(g.CULL_FACE);
      else g.enable(g.CULL_FACE);
      g.uniformMatrix4fv(u('uModelview'), false, mesh.modelview);
      g.uniformMatrix3fv(u('uNormalMatrix'), false, normalMatrix(mesh.modelview));
      setMaterial(g, p, 'uFront', mesh.front);
      setMaterial(g, p, 'uBack', mesh.back);
      g.uniform1i(u('uColorMaterialFront'), COLOR_MATERIAL[mesh.colorMaterial.front]);
      g.uniform1i(u('uColorMaterialBack'), COLOR_MATERIAL[mesh.colorMaterial.back]);

      const vao = g.createVertexArray();
      made.vaos.push(vao);
      g.bindVertexArray(vao);
      const attribute = (location, size, data) => {
        made.buffers.push(buffer(g, g.ARRAY_BUFFER, data));
        g.enableVertexAttribArray(location);
        g.vertexAttribPointer(location, size, g.FLOAT, false, 0, 0);
      };
      if (method === 'primid' || method === 'coverage') {
        // De-indexed, each corner carrying its triangle's index.
        const p = floats(mesh.positions), idx = mesh.indices ? uints(mesh.indices) : null;
        const n = 3 * mesh.triangleCount, corners = new Float32Array(3 * n), ids = new Float32Array(n);
        for (let k = 0; k < n; ++k) {
          const v = idx ? idx[k] : k;
          corners.set(p.subarray(3 * v, 3 * v + 3), 3 * k);
          ids[k] = firstTriangle + Math.floor(k / 3);
        }
        attribute(0, 3, corners);
        attribute(3, 1, ids);
        g.drawArrays(g.TRIANGLES, 0, n);
        g.bindVertexArray(null);
        firstTriangle += mesh.triangleCount;
        continue;
      }
      attribute(0, 3, floats(mesh.positions));
      attribute(1, 3, floats(mesh.normals));
      if (mesh.colors) {
        attribute(2, 4, floats(mesh.colors));
      } else {
        g.disableVertexAttribArray(2);
        g.vertexAttrib4fv(2, mesh.currentColor);  // glColor
      }
      if (mesh.indices) {
        const indices = uints(mesh.indices);
        made.buffers.push(buffer(g, g.ELEMENT_ARRAY_BUFFER, indices));
        g.drawElements(g.TRIANGLES, indices.length, g.UNSIGNED_INT, 0);
      } else {
        g.drawArrays(g.TRIANGLES, 0, mesh.vertexCount);
      }
      g.bindVertexArray(null);
    }

    const pixels = new Uint8Array(W * H * 4);
    g.pixelStorei(g.PACK_ALIGNMENT, 1);
    g.readPixels(0, 0, W, H, g.RGBA, g.UNSIGNED_BYTE, pixels);
    const error = g.getError();

    for (const b of made.buffers) g.deleteBuffer(b);
    for (const v of made.vaos) g.deleteVertexArray(v);
    g.deleteProgram(p);
    g.bindFramebuffer(g.FRAMEBUFFER, null);
    g.deleteRenderbuffer(colour);
    g.deleteRenderbuffer(depth);
    g.deleteFramebuffer(fb);
    if (error !== g.NO_ERROR) throw new Error(`GL error 0x${error.toString(16)} while drawing`);

    let bin = '';
    for (let i = 0; i < pixels.length; i += 0x8000) bin += String.fromCharCode.apply(null, pixels.subarray(i, i + 0x8000));
    return { width: W, height: H, depthBits, pixels: btoa(bin) };
  }

  window.shadelabWebgl = { info, draw };
})();
