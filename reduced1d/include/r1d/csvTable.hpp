// A small CSV table (header line, comma-separated fields) for the data files
// reduced1d and reduced1d-calibrate read: a kinematics file, DEM layers.csv
// and velocity.csv. Fields are kept as text; number() converts strictly and
// names the file, line and column when a field is not a number.
#ifndef R1D_CSV_TABLE_HPP
#define R1D_CSV_TABLE_HPP

#include <string>
#include <vector>

namespace r1d
{

class CsvTable
{
public:
    // Throws seg::InputError naming the path (unreadable, empty, a folder,
    // a row with another number of fields than the header). A UTF-8 byte
    // order mark before the header is accepted; blank lines are skipped.
    static CsvTable read(const std::string& path);

    const std::string& path() const { return path_; }
    const std::vector<std::string>& header() const { return header_; }
    std::size_t rows() const { return fields_.size(); }

    // Column index, or -1.
    int column(const std::string& name) const;
    // Throws seg::InputError naming the missing columns and what the file
    // was expected to hold (e.g. "a kinematics file t_s,z_m,u_m_s").
    void requireColumns(const std::vector<std::string>& names, const std::string& expected) const;

    const std::string& text(std::size_t row, int col) const { return fields_[row][col]; }
    // The field as a number ("nan" allowed when allowNan); InputError otherwise.
    double number(std::size_t row, int col, bool allowNan = false) const;
    // The file line number of a row (for messages).
    std::size_t line(std::size_t row) const { return lines_[row]; }

private:
    std::string path_;
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> fields_;
    std::vector<std::size_t> lines_;
};

} // namespace r1d

#endif
