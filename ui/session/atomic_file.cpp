#include "atomic_file.h"

#include <QSaveFile>

#include <ostream>
#include <streambuf>
#include <vector>

namespace tp::ui {

bool writeFileAtomically(const QString& path, const std::function<bool(QIODevice&)>& write, QString* reason) {
    QSaveFile file(path);
    if (file.open(QIODevice::WriteOnly) && write(file) && file.commit()) return true;
    if (reason) *reason = file.errorString();
    file.cancelWriting();
    return false;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* reason) {
    return writeFileAtomically(
        path, [&](QIODevice& f) { return f.write(bytes) == bytes.size(); }, reason);
}

namespace {

// A std::ostream's buffer that writes to a QIODevice: the stream fails once the device refuses a write.
class DeviceBuffer : public std::streambuf {
  public:
    explicit DeviceBuffer(QIODevice& device) : device_(device), buffer_(64 * 1024) {
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }

  protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
        return c;
    }
    int sync() override { return drain() ? 0 : -1; }

  private:
    bool drain() {
        const qint64 n = pptr() - pbase();
        if (n > 0 && device_.write(pbase(), n) != n) return false;
        setp(buffer_.data(), buffer_.data() + buffer_.size());
        return true;
    }
    QIODevice& device_;
    std::vector<char> buffer_;
};

} // namespace

bool writeStreamAtomically(const QString& path, const std::function<void(std::ostream&)>& write,
                           QString* reason) {
    return writeFileAtomically(
        path,
        [&](QIODevice& f) {
            DeviceBuffer buffer(f);
            std::ostream out(&buffer);
            write(out);
            out.flush();
            return out.good();
        },
        reason);
}

} // namespace tp::ui
