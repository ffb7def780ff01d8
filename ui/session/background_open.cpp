#include "background_open.h"

#include "build_progress.h"
#include "yaml_reader.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QTimer>

#include <atomic>
#include <thread>

namespace {
qint64 gBackgroundOpenBytes = 2 << 20; // ~1 s to build here; below it the dialog would only flash
}

qint64 backgroundOpenBytes() {
    return gBackgroundOpenBytes;
}

void setBackgroundOpenBytes(qint64 bytes) {
    gBackgroundOpenBytes = bytes;
}

std::optional<OpenedFile> openInBackground(QWidget* parent, const QString& path) {
    tp::BuildProgress progress;
    OpenedFile result;
    std::atomic<bool> done{false};
    std::thread worker([&] {
        const std::string p = path.toStdString();
        if (std::optional<std::string> text = tp::readTextFile(p, result.readErrors)) {
            tp::BuildOptions opt;
            opt.progress = &progress;
            result.build = tp::buildFromText(*text, p, opt);
            result.text = QString::fromStdString(*text);
        }
        done = true;
    });

    QProgressDialog dialog(QObject::tr("Reading %1…").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"),
                           0, 1000, parent);
    dialog.setWindowTitle(QObject::tr("Open"));
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(300);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    dialog.setValue(0);
    QEventLoop loop;
    QObject::connect(&dialog, &QProgressDialog::canceled, &loop, [&] {
        progress.cancel = true;
        dialog.setLabelText(QObject::tr("Cancelling…"));
    });
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done) {
            loop.quit();
            return;
        }
        const std::uint64_t total = progress.totalBytes;
        const std::uint64_t read = progress.bytesRead;
        if (total > 0 && !progress.cancelled()) {
            dialog.setValue(static_cast<int>(std::min<std::uint64_t>(999, read * 1000 / total)));
            // The last tenth of the text read: expanding and compiling follow, without a measure of their
            // own.
            if (read * 10 >= total * 9)
                dialog.setLabelText(
                    QObject::tr("Expanding templates and compiling %1…").arg(QFileInfo(path).fileName()));
        }
    });
    poll.start(50);
    if (!done) loop.exec();
    worker.join();
    const bool cancelled = progress.cancelled();
    QObject::disconnect(&dialog, &QProgressDialog::canceled, nullptr, nullptr); // closing emits it too
    dialog.close();
    if (cancelled) return std::nullopt;
    return result;
}
