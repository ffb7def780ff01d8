// The GUI lands with the desktop-app issue; this keeps the target in the build until then.
namespace tp::ui {
int placeholder() {
    return 0;
}
} // namespace tp::ui
