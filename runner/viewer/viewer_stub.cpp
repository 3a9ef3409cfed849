// Placeholder until the viewer lands.
namespace toyrun::viewer {
int viewer_placeholder() { return 0; }
}
