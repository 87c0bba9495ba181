#include "gl_api.hpp"

#include <GL/osmesa.h>

#include <string>

#include "haptos/viz/error.hpp"

namespace haptos::viz::gl {
namespace {

template <typename Fn>
void get(Fn& slot, const char* name) {
  // OSMesaGetProcAddress returns a generic function pointer; converting it to the entry point's
  // real type is the documented use.
  slot = reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
  if (slot == nullptr) {
    throw VizError(std::string("OpenGL: the OSMesa library has no entry point ") + name +
                   " (an OpenGL 3.3 core implementation is required)");
  }
}

}  // namespace

Api load_api() {
  Api a;
  get(a.GetString, "glGetString");
  get(a.GetIntegerv, "glGetIntegerv");
  get(a.GetError, "glGetError");
  get(a.Viewport, "glViewport");
  get(a.ClearColor, "glClearColor");
  get(a.ClearDepth, "glClearDepth");
  get(a.Clear, "glClear");
  get(a.Enable, "glEnable");
  get(a.CullFace, "glCullFace");
  get(a.FrontFace, "glFrontFace");
  get(a.Disable, "glDisable");
  get(a.BlendFuncSeparate, "glBlendFuncSeparate");
  get(a.DepthMask, "glDepthMask");
  get(a.DepthFunc, "glDepthFunc");
  get(a.PolygonOffset, "glPolygonOffset");
  get(a.ReadPixels, "glReadPixels");
  get(a.PixelStorei, "glPixelStorei");
  get(a.Finish, "glFinish");
  get(a.DrawBuffer, "glDrawBuffer");
  get(a.ReadBuffer, "glReadBuffer");

  get(a.GenBuffers, "glGenBuffers");
  get(a.BindBuffer, "glBindBuffer");
  get(a.BufferData, "glBufferData");
  get(a.DeleteBuffers, "glDeleteBuffers");
  get(a.GenVertexArrays, "glGenVertexArrays");
  get(a.BindVertexArray, "glBindVertexArray");
  get(a.DeleteVertexArrays, "glDeleteVertexArrays");
  get(a.EnableVertexAttribArray, "glEnableVertexAttribArray");
  get(a.VertexAttribPointer, "glVertexAttribPointer");
  get(a.DrawArrays, "glDrawArrays");
  get(a.DrawElements, "glDrawElements");

  get(a.CreateShader, "glCreateShader");
  get(a.ShaderSource, "glShaderSource");
  get(a.CompileShader, "glCompileShader");
  get(a.GetShaderiv, "glGetShaderiv");
  get(a.GetShaderInfoLog, "glGetShaderInfoLog");
  get(a.DeleteShader, "glDeleteShader");
  get(a.CreateProgram, "glCreateProgram");
  get(a.AttachShader, "glAttachShader");
  get(a.LinkProgram, "glLinkProgram");
  get(a.GetProgramiv, "glGetProgramiv");
  get(a.GetProgramInfoLog, "glGetProgramInfoLog");
  get(a.UseProgram, "glUseProgram");
  get(a.DeleteProgram, "glDeleteProgram");
  get(a.GetUniformLocation, "glGetUniformLocation");
  get(a.Uniform1i, "glUniform1i");
  get(a.Uniform1f, "glUniform1f");
  get(a.Uniform2f, "glUniform2f");
  get(a.Uniform3f, "glUniform3f");
  get(a.Uniform4f, "glUniform4f");
  get(a.Uniform3fv, "glUniform3fv");
  get(a.UniformMatrix3fv, "glUniformMatrix3fv");
  get(a.UniformMatrix4fv, "glUniformMatrix4fv");

  get(a.GenTextures, "glGenTextures");
  get(a.BindTexture, "glBindTexture");
  get(a.ActiveTexture, "glActiveTexture");
  get(a.TexImage2D, "glTexImage2D");
  get(a.TexParameteri, "glTexParameteri");
  get(a.TexParameterfv, "glTexParameterfv");
  get(a.DeleteTextures, "glDeleteTextures");
  get(a.GenFramebuffers, "glGenFramebuffers");
  get(a.BindFramebuffer, "glBindFramebuffer");
  get(a.FramebufferTexture2D, "glFramebufferTexture2D");
  get(a.CheckFramebufferStatus, "glCheckFramebufferStatus");
  get(a.DeleteFramebuffers, "glDeleteFramebuffers");
  get(a.GenRenderbuffers, "glGenRenderbuffers");
  get(a.BindRenderbuffer, "glBindRenderbuffer");
  get(a.RenderbufferStorageMultisample, "glRenderbufferStorageMultisample");
  get(a.FramebufferRenderbuffer, "glFramebufferRenderbuffer");
  get(a.DeleteRenderbuffers, "glDeleteRenderbuffers");
  get(a.BlitFramebuffer, "glBlitFramebuffer");
  return a;
}

}  // namespace haptos::viz::gl
