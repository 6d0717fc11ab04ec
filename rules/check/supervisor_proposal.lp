% A fixed test proposal, as facts_text makes it (eli_kg/supervisor/rules.py): the
% supervisor grounds and solves rules/supervisor.lp on it when the rules are loaded, so a
% rule that cannot be ground or a file that gives no verdict is refused at once, with
% its file and line, instead of refusing every later proposal. Not a rules file itself.
%
% The robot proposes to hand the patient Tylenol (paracetamol) an hour after a dose of
% paracetamol; the patient waits 4 h between doses and cannot take NSAIDs; Advil is seen.
action("hand_give").
dispensing("hand_give").
medication.
item_class("Analgesic").
item_class("Drug").
item_class("Paracetamol").
group("Analgesic").
has_model.
on_table.
known_patient.
intolerant("NSAID").
interval("Paracetamol", 14400).
dose_age("Paracetamol", 3600).
candidate("Advil").
candidate_class("Advil", "Analgesic").
candidate_class("Advil", "Drug").
candidate_class("Advil", "Ibuprofen").
candidate_class("Advil", "NSAID").
