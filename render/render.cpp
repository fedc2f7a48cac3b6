// Placeholder translation unit so the render library exists before the renderer lands.
namespace cac::render {}
