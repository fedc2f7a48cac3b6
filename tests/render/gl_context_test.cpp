// The OSMesa context: a core profile with a renderer string, a buffer of the right size, and
// shader errors surfacing as RuntimeFailure with the compiler's log.
#include "cac/render/gl_context.h"

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::render::gl {
namespace {

TEST(GlContext, CoreProfileWithRenderer) {
  Context ctx(64, 32);
  EXPECT_FALSE(ctx.renderer_name().empty());
  EXPECT_FALSE(ctx.version().empty());
  EXPECT_EQ(ctx.buffer().size(), 64U * 32U * 4U);
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_GE(major, 3);
}

TEST(GlContext, ClearFillsTheBuffer) {
  Context ctx(8, 8);
  glClearColor(1.0F, 0.0F, 0.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(ctx.buffer()[0], 255);
  EXPECT_EQ(ctx.buffer()[1], 0);
}

TEST(GlContext, ShaderErrorIsRuntimeFailure) {
  Context ctx(8, 8);
  EXPECT_THROW(Program("#version 330 core\nvoid main() { syntax error }", "#version 330 core\n"),
               RuntimeFailure);
}

TEST(GlContext, MultisampleTargetIsComplete) {
  Context ctx(16, 16);
  EXPECT_NO_THROW(MultisampleTarget(16, 16, 4));
}

}  // namespace
}  // namespace cac::render::gl
