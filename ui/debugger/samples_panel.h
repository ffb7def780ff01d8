// The Samples dock: the input scenario (SPEC §5), one row per sample; sample i is applied at the start of
// tick i + 1. Columns are the variables any sample sets; an empty cell leaves the variable as it is.
// The row the shown tick applied is highlighted. Every edit builds a new sample list and hands it to
// DocumentSession::setSamples, which keeps the history up to the shown tick and drops the rest.
// Edits keep each sample's own key order, so that a saved file does not change more than was edited.
// On the JavaScript memory a variable's cell takes any YAML value (5, true, 'text', {a: 1}, [1, 2]) and
// shows it in the same flow form; node states and numeric documents take numbers only.
#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QModelIndex;
class QTableView;
class QToolButton;

namespace tp {
class Value;
}

namespace tp::ui {

class DocumentSession;
class SamplesModel;

class SamplesPanel : public QWidget {
    Q_OBJECT
  public:
    explicit SamplesPanel(DocumentSession* session, QWidget* parent = nullptr);
    ~SamplesPanel() override;

    QTableView* table() const { return table_; }
    int rowCount() const;
    QStringList columns() const;
    // The text of a cell ("" when the sample does not set the variable).
    QString cellText(int row, const QString& variable) const;
    // The highlighted row: the sample the shown tick applied (-1: none).
    int highlightedRow() const;
    QString statusText() const;

  public slots:
    // Inserts a copy of the current sample after it, or an empty sample at the end when none is current.
    void addSample();
    void removeSelected();
    void moveSelectedUp();
    void moveSelectedDown();
    // Sets one cell: a number as the file format writes one (on the JavaScript memory a YAML value for a
    // variable); "" removes the variable from the sample. Returns false (and changes nothing) when the
    // text is not one, with the reason in statusText().
    bool setCell(int row, const QString& variable, const QString& text);
    // Adds an empty column for a variable no sample sets yet (it stays until the document changes).
    void addVariable(const QString& name);
    // Replaces the scenario with an input file's samples (DocumentSession::loadSamplesFile).
    bool openInputFile(const QString& path);
    // The "Open input file…" button: asks for a file, then openInputFile().
    void chooseInputFile();
    // The "Add variable…" button: asks for a name, then addVariable().
    void chooseVariable();

  private:
    void commit(const Value& samples, int currentRow);
    bool setValueCell(int row, const QString& variable, const QString& text);
    void updateHighlight();
    void updateButtons();
    int currentRow() const;

    DocumentSession* session_;
    SamplesModel* model_;
    QTableView* table_;
    QLabel* status_;
    QToolButton* removeButton_;
    QToolButton* upButton_;
    QToolButton* downButton_;
    int highlighted_ = -1;
};

} // namespace tp::ui
