// Placeholder translation unit so the tasks library exists before its first task lands.
namespace cac::tasks {}
