// The core's reader of OpenFOAM-format dictionaries (seg/dictionary.hpp):
// what the materials/ files and the fit files use, and the one-line errors
// naming the file, line and entry for what it refuses.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "seg/dictionary.hpp"
#include "seg/errors.hpp"
#include "testSupport.hpp"

using Contains = segtest::MessageContains;

TEST_CASE("dictionary: entries, sub-dictionaries, lists, strings and comments", "[dictionary]")
{
    const std::string text = "FoamFile { version 2.0; format ascii; class dictionary; object m; }\n"
                             "// a line comment with ; and { }\n"
                             "description \"glass \\\"beads\\\"; 0.5 mm\";\n"
                             "/* a block\n comment */ muI\n{\n    muS 0.381863; // tan(20.9 deg)\n"
                             "    mu2 6.43468e-1;\n    I0 0.279;\n}\n"
                             "row (1 -2.5 3e-3);\n"
                             "muI { muS 0.4; }\n";   // a later entry replaces the earlier one
    const seg::Dictionary d = seg::Dictionary::parse(text, "m");
    CHECK(d.keys() == std::vector<std::string>({"FoamFile", "description", "muI", "row"}));
    CHECK(d.subDict("FoamFile").getScalar("version") == 2.0);
    CHECK(d.getWord("description") == "glass \"beads\"; 0.5 mm");
    CHECK(d.subDict("muI").getScalar("muS") == 0.4);
    CHECK_FALSE(d.subDict("muI").found("mu2"));   // replaced whole, as OpenFOAM does
    CHECK(d.getScalarList("row") == std::vector<double>({1.0, -2.5, 3e-3}));
    CHECK(d.isDict("muI"));
    CHECK_FALSE(d.isDict("row"));
    // the line of an entry, for messages
    const seg::Dictionary e = seg::Dictionary::parse("a 1;\n\nb\n{\n  c 2;\n}\n", "f");
    CHECK(e.where("a") == "f line 1");
    CHECK(e.subDict("b").where("c") == "f line 5");
    CHECK(e.subDict("b").entryName("c") == "entry 'b/c'");
}

TEST_CASE("dictionary: malformed text and wrong types are one-line errors naming the line", "[dictionary]")
{
    auto error = [](const std::string& text) {
        try
        {
            seg::Dictionary::parse(text, "bad");
        }
        catch (const seg::InputError& e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(error("a 1") == "bad line 1: entry 'a' has no closing ';', expected 'keyword value;'");
    CHECK(error("a { b 1;\n") == "bad line 1: sub-dictionary 'a' is not closed, expected a '}'");
    CHECK(error("a 1;\n}") == "bad line 2: a '}' without its '{'");
    CHECK(error("/* open") == "bad line 1: a /* comment is not closed, expected */");
    CHECK(error("a \"open;") == "bad line 1: a string is not closed, expected a closing \"");
    CHECK(error("\n#include \"other\"") ==
          "bad line 2: '#include': directives and macros are not read here, expected plain entries (keyword value;)");
    CHECK(error("a $b;").find("'$b': directives and macros") != std::string::npos);
    CHECK(error("a ) 1;") == "bad line 1: entry 'a': a ')' without its '('");
    const seg::Dictionary d = seg::Dictionary::parse("x abc;\ny 1 2;\nz { }\nw (1 q);\nv 1e999;", "f");
    CHECK_THROWS_MATCHES(d.getScalar("x"), seg::InputError,
                         Contains("f line 1: entry 'x' is 'abc', expected one finite number"));
    CHECK_THROWS_MATCHES(d.getScalar("y"), seg::InputError, Contains("entry 'y' is 2 values"));
    CHECK_THROWS_MATCHES(d.getScalar("z"), seg::InputError, Contains("entry 'z' is a sub-dictionary"));
    CHECK_THROWS_MATCHES(d.getScalar("v"), seg::InputError, Contains("entry 'v' is '1e999'"));
    CHECK_THROWS_MATCHES(d.getScalarList("w"), seg::InputError, Contains("'q' is not a finite number"));
    CHECK_THROWS_MATCHES(d.getScalarList("x"), seg::InputError, Contains("entry 'x' is not a list"));
    CHECK_THROWS_MATCHES(d.subDict("x"), seg::InputError, Contains("entry 'x' is not a sub-dictionary"));
    CHECK_THROWS_MATCHES(d.subDict("z").getScalar("muS"), seg::InputError,
                         Contains("f: no entry 'z/muS' in 'z' (line 3), expected 'muS ...;'"));
    CHECK_THROWS_MATCHES(seg::Dictionary::readFile(SEG_DATA_DIR, "material file"), seg::InputError,
                         Contains("is a folder, expected a dictionary file"));
    CHECK_THROWS_MATCHES(seg::Dictionary::readFile("/dev/zero", "material file"), seg::InputError,
                         Contains("binary content"));
}
