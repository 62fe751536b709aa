# The catalogue of bad inputs. Each case is a folder of tests/data/bad/ holding a small model
# (model.kdsl and the files it imports); tests/test_bad_inputs.py runs `kdsl check` on it and
# asserts exit status 1, no traceback, every finding listed under `expect` (code, then
# file:line:column relative to the case folder; `warning` for warnings), and the whole rendered
# output against the golden file expected.txt beside the model.
# Cases made by the test itself: a 5 MB model with an error on its last line, random binary
# junk as a model file, a nonexistent model folder (exit 2).

syntax-unexpected-character:
  about: "a character that starts no token ($)"
  expect:
    - KD001 model.kdsl:3:21
syntax-single-quotes:
  about: "a string in single quotes"
  expect:
    - KD001 model.kdsl:2:36
syntax-unexpected-token:
  about: "a word where the line should end"
  expect:
    - KD002 model.kdsl:2:26
syntax-missing-colon:
  about: "an attribute without ':' between its name and type"
  expect:
    - KD002 model.kdsl:3:12
syntax-missing-comma:
  about: "two arguments without ',' between them"
  expect:
    - KD002 model.kdsl:8:32
syntax-missing-paren:
  about: "a '(' never closed; the error surfaces on a later line, shown at the '('"
  expect:
    - KD002 model.kdsl:3:22
syntax-missing-paren-eof:
  about: "the file ends inside '('"
  expect:
    - KD003 model.kdsl:3:26
syntax-unterminated-string:
  about: "a string without its closing quote"
  expect:
    - KD010 model.kdsl:2:5
syntax-unexpected-indent:
  about: "a line indented deeper than a block opens"
  expect:
    - KD004 model.kdsl:3:9
syntax-dedent-no-level:
  about: "a dedent to a column no enclosing block starts at"
  expect:
    - KD004 model.kdsl:4:3
syntax-tabs:
  about: "a block indented with a tab on one line and spaces on the next"
  expect:
    - KD004 model.kdsl:4:5
syntax-missing-block-body:
  about: "a block header ('objects') without its indented body"
  expect:
    - KD002 model.kdsl:6:5
syntax-eof-in-block:
  about: "the file ends right after a block header ('requires')"
  expect:
    - KD003 model.kdsl:6:5
syntax-misspelt-keyword:
  about: "a misspelt keyword at the top level (did you mean 'class')"
  expect:
    - KD002 model.kdsl:2:1
syntax-bad-cardinality:
  about: "a cardinality written [1-4]"
  expect:
    - KD002 model.kdsl:2:18
syntax-numeric-effect:
  about: "'increase f(x) 1' without 'by'"
  expect:
    - KD002 model.kdsl:7:32
syntax-number-out-of-range:
  about: "a number beyond the range of a double"
  expect:
    - KD010 model.kdsl:2:24
syntax-errors-in-two-files:
  about: "a syntax error in each of two imported files: both reported"
  expect:
    - KD003 objects.kdsl:2:21
    - KD002 predicates.kdsl:1:29
empty-file:
  about: "an empty model file"
  expect:
    - KD013 model.kdsl:1:1
binary-import:
  about: "an import of a binary file"
  expect:
    - KD006 junk.bin:1:1
non-utf8:
  about: "a model file saved as Latin-1"
  expect:
    - KD006 model.kdsl:3:23
deep-nesting:
  about: "a formula nested 1000 parentheses deep"
  expect:
    - KD009 model.kdsl:2:87
missing-import:
  about: "an import of a file that does not exist"
  expect:
    - KD007 model.kdsl:2:8
import-cycle:
  about: "model -> objects -> parts -> objects"
  expect:
    - KD008 parts.kdsl:1:8
import-folder:
  about: "an import of a folder"
  expect:
    - KD007 model.kdsl:1:8
unknown-attribute-type:
  about: "an attribute of an unknown type (did you mean)"
  expect:
    - KD110 model.kdsl:6:7 warning
    - KD101 model.kdsl:8:12
unknown-parent:
  about: "a class extending an unknown class"
  expect:
    - KD110 model.kdsl:4:7 warning
    - KD101 model.kdsl:4:14
unknown-parameter-type:
  about: "a predicate parameter of an unknown class"
  expect:
    - KD101 model.kdsl:4:48
unknown-predicate:
  about: "a precondition using an unknown predicate"
  expect:
    - KD101 model.kdsl:9:9
unknown-relation:
  about: "a spatial definition using an unknown relation"
  expect:
    - KD101 model.kdsl:8:60
unknown-function:
  about: "a comparison using an unknown function"
  expect:
    - KD101 model.kdsl:8:35
unknown-detector:
  about: "a failure mode detected by an unknown predicate"
  expect:
    - KD101 model.kdsl:11:21
unknown-usecase-scenario:
  about: "a use case naming an unknown scenario"
  expect:
    - KD101 model.kdsl:15:22
unknown-world-class:
  about: "a nested world instance of an unknown class"
  expect:
    - KD101 model.kdsl:20:21
unknown-world-attribute:
  about: "a world value for an attribute the class lacks"
  expect:
    - KD113 model.kdsl:21:13
unknown-path-attribute:
  about: "a path robot.EndEfector through a misspelt attribute"
  expect:
    - KD113 model.kdsl:10:44
unknown-world-reference:
  about: "a reference to a world instance that does not exist"
  expect:
    - KD101 model.kdsl:19:22
duplicate-type-name:
  about: "a class with the name of a simple type"
  expect:
    - KD102 model.kdsl:3:7
    - KD110 model.kdsl:6:7 warning
duplicate-signature:
  about: "a function with the name of a predicate"
  expect:
    - KD102 model.kdsl:4:10
duplicate-parameter:
  about: "an action with two parameters of one name"
  expect:
    - KD102 model.kdsl:6:39
duplicate-object:
  about: "a scenario object declared twice"
  expect:
    - KD102 model.kdsl:8:9
duplicate-inherited-attribute:
  about: "an attribute redefined over an inherited one, and one defined twice"
  expect:
    - KD102 model.kdsl:7:5
    - KD102 model.kdsl:8:5
    - KD110 model.kdsl:10:7 warning
inheritance-cycle:
  about: "SolidObject is Kit, KitTray is SolidObject, Kit is KitTray"
  expect:
    - KD103 model.kdsl:3:14
    - KD110 model.kdsl:5:7 warning
wrong-arity:
  about: "too many and too few arguments of predicates"
  expect:
    - KD104 model.kdsl:9:28
    - KD104 model.kdsl:11:9
wrong-arity-formula:
  about: "built-in relations with one and three arguments"
  expect:
    - KD104 model.kdsl:1:47
    - KD104 model.kdsl:1:72
argument-type-mismatch:
  about: "arguments of the wrong classes (a Part where its superclass SolidObject is expected is fine)"
  expect:
    - KD105 model.kdsl:14:27
    - KD105 model.kdsl:14:32
scenario-argument-type-mismatch:
  about: "scenario objects of the wrong classes"
  expect:
    - KD105 model.kdsl:16:33
    - KD105 model.kdsl:16:46
function-as-predicate:
  about: "a function written as a precondition"
  expect:
    - KD106 model.kdsl:8:9
predicate-as-function:
  about: "a predicate increased like a function"
  expect:
    - KD107 model.kdsl:11:18
unknown-parameter:
  about: "an effect on a name that is not a parameter of the action"
  expect:
    - KD108 model.kdsl:12:33
undeclared-object:
  about: "a goal about an object the scenario does not declare"
  expect:
    - KD109 model.kdsl:13:35
unused-definitions:
  about: "a type, a class, a predicate, a function and a relation nothing uses (warnings)"
  expect:
    - KD110 model.kdsl:2:6 warning
    - KD110 model.kdsl:5:7 warning
    - KD110 model.kdsl:9:11 warning
    - KD110 model.kdsl:10:10 warning
    - KD110 model.kdsl:11:10 warning
    - KD110 model.kdsl:19:7 warning
    - KD101 model.kdsl:20:12
invalid-cardinality:
  about: "cardinalities [4..2] and [0..0]"
  expect:
    - KD111 model.kdsl:4:16
    - KD111 model.kdsl:5:17
abstract-instance:
  about: "world instances of abstract classes, top-level and nested"
  expect:
    - KD112 model.kdsl:19:18
    - KD112 model.kdsl:21:30
world-value-kind:
  about: "world values of the wrong kind: a string for a decimal, a name for a string, ..."
  expect:
    - KD114 model.kdsl:22:21
    - KD114 model.kdsl:23:26
    - KD114 model.kdsl:24:23
    - KD114 model.kdsl:25:19
    - KD114 model.kdsl:26:19
world-wrong-class:
  about: "world instances and references of classes that do not fit"
  expect:
    - KD105 model.kdsl:23:21
    - KD105 model.kdsl:25:21
    - KD105 model.kdsl:27:17
    - KD105 model.kdsl:28:21
    - KD105 model.kdsl:29:21
missing-required-attribute:
  about: "a world instance without required values (warnings) and a misspelt attribute"
  expect:
    - KD115 model.kdsl:21:9 warning
    - KD115 model.kdsl:22:21 warning
    - KD115 model.kdsl:22:21 warning
    - KD113 model.kdsl:22:33
value-outside-restriction:
  about: "values outside their types: bounds, enumeration, integer, NMTOKEN, dateTime"
  expect:
    - KD116 model.kdsl:22:21
    - KD116 model.kdsl:23:19
    - KD116 model.kdsl:24:20
    - KD116 model.kdsl:25:21
    - KD116 model.kdsl:26:22
empty-restriction:
  about: "simple types whose bounds admit no value"
  expect:
    - KD117 model.kdsl:1:6
    - KD117 model.kdsl:2:6
reserved-name:
  about: "a class named like a built-in type, a Name attribute, a relation named like a built-in relation"
  expect:
    - KD118 model.kdsl:1:7
    - KD118 model.kdsl:4:5
    - KD118 model.kdsl:7:10
failure-mode:
  about: "occurrence above 100%, severities outside 1..10, a function and an unusable predicate as detectors"
  expect:
    - KD119 model.kdsl:15:61
    - KD119 model.kdsl:17:36
    - KD119 model.kdsl:18:39
    - KD106 model.kdsl:19:43
    - KD119 model.kdsl:19:50
invalid-setting:
  about: "a misspelt setting, a negative contact tolerance, an unknown class as xml_root"
  expect:
    - KD110 model.kdsl:1:7 warning
    - KD120 model.kdsl:4:5
    - KD120 model.kdsl:5:24
    - KD120 model.kdsl:6:15
wrong-kind:
  about: "simple types where classes are needed, a relation used as a precondition"
  expect:
    - KD121 model.kdsl:3:15
    - KD121 model.kdsl:5:17
    - KD121 model.kdsl:12:24
    - KD121 model.kdsl:14:9
    - KD121 model.kdsl:20:12
invalid-init:
  about: "a negated fact, a comparison and a function given two values in an initial state"
  expect:
    - KD122 model.kdsl:11:9
    - KD122 model.kdsl:13:9
    - KD102 model.kdsl:14:9
recursive-definition:
  about: "two relations defined in terms of each other"
  expect:
    - KD123 model.kdsl:1:41
bounds-on-string:
  about: "a string type with a numeric bound"
  expect:
    - KD124 model.kdsl:1:25
several-files:
  about: "semantic errors in three files of one model, all in one run"
  expect:
    - KD105 actions.kdsl:5:21
    - KD105 actions.kdsl:5:27
    - KD109 model.kdsl:10:30
    - KD101 objects.kdsl:2:13
world-too-many-values:
  about: "a single-valued attribute given on two lines, a [0..4] attribute given five values"
  expect:
    - KD102 model.kdsl:22:21
    - KD114 model.kdsl:23:13
yaml-semantic-errors:
  about: "the YAML spelling: findings point at the name inside the YAML scalar"
  expect:
    - KD101 model.yaml:5:23
    - KD101 model.yaml:9:34
    - KD108 model.yaml:14:33
    - KD101 model.yaml:15:9
    - KD109 model.yaml:21:35
    - KD101 model.yaml:28:21
crcl-and-semantic-errors:
  about: "unknown types (KD101) and robot commands that are no CRCL (KD401, KD403), all in one run; a parameter of an unknown class is reported once, by the rules"
  expect:
    - KD101 model.kdsl:12:13
    - KD101 model.kdsl:16:45
    - KD401 model.kdsl:23:9
    - KD403 model.kdsl:24:25
