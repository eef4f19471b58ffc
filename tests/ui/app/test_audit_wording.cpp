// The Audit page's "what changed" and the account service's refusals in the administrator's
// words, in English and French: every key that the writers store (run for real on a
// temporary file) has words, the values read as the forms show them, an unknown key shows
// as stored, and each refusal code has its sentence.
#include <set>
#include <string>
#include <vector>

#include <QApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "core/math/degrees.h"
#include "core/model/plant_params.h"
#include "db/audit_log.h"
#include "db/database.h"
#include "db/session_audit.h"
#include "db/session_repository.h"
#include "db/subject_repository.h"
#include "db/weights_repository.h"
#include "services/accounts/account_service.h"
#include "services/records/change_set.h"
#include "services/records/session_records.h"
#include "services/records/subject_records.h"
#include "ui/app/accounts/account_text.h"
#include "ui/app/audit/audit_change_text.h"
#include "ui/app/audit/audit_end_causes.h"
#include "ui/app/audit/audit_table_model.h"
#include "ui/app/audit/audit_text.h"
#include "ui/app/window/translation.h"
#include "ui/report/session_text.h"

namespace exo::ui::test {
namespace {

using accounts::AccountProblem;
using accounts::AccountProblemCode;

db::Subject subject() {
    db::Subject s;
    s.code = "P-0042";
    s.sex = 'F';
    s.birth_year = 1961;
    s.body_mass_kg = 70.0;
    s.height_m = 1.70;
    return s;
}

db::ExerciseRecord exercise() {
    db::ExerciseRecord r;
    r.exercise.name = "slow elbow";
    r.exercise.duration = 60.0;
    r.exercise.joints[1].A = toRadians(45.0);
    r.exercise.joints[1].B = toRadians(30.0);
    r.exercise.joints[1].omega = 0.5;
    r.ramp_in_s = 5.0;
    return r;
}

// What every writer stores, run for real on a temporary file: accounts and logins,
// subjects, a session with its weights, a stop and an e-stop, a report and a config change.
// Then the rows whose writers need a whole recorded session (the note, the CSV and JSON
// exports, the rescue import), with the keys services/records/session_records.cpp writes.
std::vector<db::AuditRow> everyKindOfRow(const QString& dir) {
    db::Database database((dir + QStringLiteral("/audit.sqlite")).toStdString());
    db::Connection& c = database.connection();
    accounts::AccountService service(
        c, [] { return std::chrono::system_clock::now(); }, accounts::kTestCost);
    const accounts::Actor admin =
        service.createFirstAdmin("root", "Test Administrator", "admin-password-1");
    service.addAccount(admin, "anna", "Anna B.", accounts::Role::Therapist, "therapist-password-1");
    (void)service.login("nobody", "the wrong one", "gui");
    for (int i = 0; i < accounts::kMaxFailedLogins; ++i)
        (void)service.login("anna", "the wrong one", "cli");
    (void)service.login("anna", "therapist-password-1", "cli");  // locked out
    service.disable(admin, "anna");

    records::SubjectRecords subjects(c, admin);
    db::Subject s = subject();
    subjects.add(s, PlantParams{}.limits);
    s.body_mass_kg = 72.5;
    s.dominant_side = "left";
    s.rom[1] = db::RangeOfMotion{toRadians(10.0), toRadians(130.0)};
    subjects.update(s, PlantParams{}.limits);
    subjects.setArchived(s.code, true);
    subjects.remove(s.code);

    const db::SessionAudit who{accounts::auditUser(admin), "P-0042"};
    db::WeightsRecord weights;
    weights.id = 3;
    weights.controller_kind = "nn-itsm";
    weights.version = 2;
    weights.session_id = 5;
    db::auditSessionStart(c, who, 7, "paper", "nn-itsm", "sim", &weights);
    SessionEvent stop;
    stop.t = 12.5;
    stop.code = EventCode::StopRequested;
    db::auditSessionEvent(c, who, 7, stop);
    stop.code = EventCode::EmergencyStop;
    db::auditSessionEvent(c, who, 7, stop);
    db::auditSessionEnd(c, who, 7, "aborted", "emergency_stop at t = 12.500 s", &weights);
    records::recordReportExport(c, admin, {std::nullopt, "P-0042", "/tmp/progress.pdf"});
    records::recordConfigChange(c, admin, "config.yaml", "a: 1", "a: 2");

    std::vector<db::AuditRow> rows = db::audit::list(c);
    const auto add = [&](const char* action, const nlohmann::json& changes) {
        db::AuditRow r;
        r.action = action;
        r.changes = changes.dump();
        rows.push_back(r);
    };
    add("exercise.create", records::changeSet(nullptr, records::exerciseFields(exercise())));
    add("session.note", {{"note", {{"old", ""}, {"new", "tired"}}}});
    add("export.csv", {{"path", "/tmp/s.csv"}, {"rows", 60000}});
    add("rescue.import", {{"path", "/tmp/r.rescue"},
                          {"lost_session_id", 4},
                          {"samples", 1200},
                          {"subject_created", false},
                          {"exercise_created", true},
                          {"run_by", "anna"},
                          {"run_by_found", true}});
    return rows;
}

const db::AuditRow& first(const std::vector<db::AuditRow>& rows, const std::string& action) {
    for (const db::AuditRow& r : rows)
        if (r.action == action) return r;
    qFatal("no row %s", action.c_str());
}

}  // namespace

class AuditWordingTests : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        rows_ = everyKindOfRow(dir_.path());
    }
    void cleanup() { installTranslation(*qApp, QStringLiteral("en")); }

    // Not one stored key reaches the page as it is, in either language.
    void everyKeyTheWritersStoreHasWords() {
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("fr")}) {
            QVERIFY(installTranslation(*qApp, language));
            std::set<QString> keys;
            for (const db::AuditRow& r : rows_) {
                const QJsonObject o =
                    QJsonDocument::fromJson(QByteArray::fromStdString(r.changes)).object();
                for (auto it = o.begin(); it != o.end(); ++it) keys.insert(it.key());
            }
            QVERIFY(keys.size() > 40);
            for (const QString& key : keys)
                QVERIFY2(AuditChangeText::field(key) != key,
                         qPrintable(language + QStringLiteral(": ") + key));
        }
    }

    void subjectFieldsAsTheFormShowsThem() {
        const db::AuditRow& edit = first(rows_, "subject.edit");
        QCOMPARE(AuditText::changes(edit.action, edit.changes),
                 QStringLiteral("Body mass: 70.0 kg → 72.5 kg; Dominant side: not given → left; "
                                "Elbow range: device range → 10° to 130°"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(AuditText::changes(edit.action, edit.changes),
                 QStringLiteral("Masse corporelle : 70,0 kg → 72,5 kg; Côté dominant : non "
                                "précisé → gauche; Plage du coude : plage de l'appareil → de "
                                "10° à 130°"));
        // A creation shows what was set, a removal what there was: no "(none) →".
        const db::AuditRow& created = first(rows_, "subject.create");
        QCOMPARE(AuditText::changes(created.action, created.changes),
                 QStringLiteral("Archivé : non; Année de naissance : 1961; Masse corporelle : "
                                "70,0 kg; Code : P-0042; Taille : 1,70 m; Notes : (vide); "
                                "Sexe : F"));
        const db::AuditRow& removed = first(rows_, "subject.remove");
        QVERIFY2(AuditText::changes(removed.action, removed.changes)
                     .contains(QStringLiteral("Plage du coude : de 10° à 130°;")),
                 qPrintable(AuditText::changes(removed.action, removed.changes)));
        const db::AuditRow& archived = first(rows_, "subject.archive");
        QCOMPARE(AuditText::changes(archived.action, archived.changes),
                 QStringLiteral("Archivé : non → oui"));
    }

    void exerciseMotionInDegrees() {
        const db::AuditRow& created = first(rows_, "exercise.create");
        QCOMPARE(AuditText::changes(created.action, created.changes),
                 QStringLiteral("Duration: 60 s; Elbow motion: A 45.0°, B 30.0°, ω 0.5 rad/s, "
                                "φ 0.0°; Shoulder motion: A 0.0°, B 0.0°, ω 0 rad/s, φ 0.0°; "
                                "Name: slow elbow; Notes: (empty); Ramp-in: 5 s"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(AuditText::changes(created.action, created.changes),
                 QStringLiteral("Durée : 60 s; Mouvement du coude : A 45,0°, B 30,0°, "
                                "ω 0,5 rad/s, φ 0,0°; Mouvement de l'épaule : A 0,0°, B 0,0°, "
                                "ω 0 rad/s, φ 0,0°; Nom : slow elbow; Notes : (vide); "
                                "Montée progressive : 5 s"));
    }

    void sessionsAndWeightsAsTheSessionPageSaysThem() {
        const auto fr = [&](const char* action) {
            const db::AuditRow& r = first(rows_, action);
            return AuditText::changes(r.action, r.changes);
        };
        const db::AuditRow& start = first(rows_, "session.start");
        QCOMPARE(AuditText::changes(start.action, start.changes),
                 QStringLiteral(
                     "Backend: Simulator; Controller: Adaptive neural network (NN-ITSM); Exercise: "
                     "paper; Starting weights: learned weights v2"));
        // One number for a set, its version, as the Session page's "v2 of session #5": the
        // row's id (3) is not shown beside it.
        const db::AuditRow& saved = first(rows_, "weights.saved");
        QCOMPARE(AuditText::object(saved), QStringLiteral("learned weights v2 (P-0042)"));
        QCOMPARE(
            AuditText::changes(saved.action, saved.changes),
            QStringLiteral("Controller: Adaptive neural network (NN-ITSM); Learned in session: #5; "
                           "Session: #7"));
        // A row stored before the version was kept beside the id names it as a record.
        db::AuditRow old_start;
        old_start.action = "session.start";
        old_start.changes = R"({"initial_weights_id": 3})";
        QCOMPARE(AuditText::changes(old_start.action, old_start.changes),
                 QStringLiteral("Starting weights: learned set, record 3"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(fr("session.start"),
                 QStringLiteral(
                     "Matériel : Simulateur; Contrôleur : Réseau de neurones adaptatif (NN-ITSM); "
                     "Exercice : paper; Paramètres de départ : paramètres appris v2"));
        // A row stored with t alone (before the exercise's clock tau was kept beside it): the
        // session time, named as such.
        QCOMPARE(fr("session.stop"),
                 QStringLiteral("Événement : arrêt demandé; Temps de séance : 12,5 s"));
        QCOMPARE(fr("session.estop"),
                 QStringLiteral("Événement : arrêt d'urgence; Temps de séance : 12,5 s"));
        // The end's reason is the session's stored text (English); its status is worded.
        QCOMPARE(fr("session.abort"),
                 QStringLiteral("Fin : emergency_stop at t = 12.500 s; État : interrompue "
                                "(arrêt)"));
        QCOMPARE(
            fr("weights.saved"),
            QStringLiteral(
                "Contrôleur : Réseau de neurones adaptatif (NN-ITSM); Appris lors de la séance : "
                "n° 5; Séance : n° 7"));
        QCOMPARE(AuditText::object(first(rows_, "weights.saved")),
                 QStringLiteral("paramètres appris v2 (P-0042)"));
        QCOMPARE(fr("weights.reused"), fr("weights.saved"));
        QCOMPARE(AuditChangeText::value(QStringLiteral("initial_weights_id"), QJsonValue()),
                 QStringLiteral("aucun (apprentissage depuis zéro)"));
        QCOMPARE(AuditChangeText::value(QStringLiteral("backend"), QStringLiteral("can:can0")),
                 QStringLiteral("SocketCAN can0"));
        QCOMPARE(AuditChangeText::value(QStringLiteral("status"), QStringLiteral("ended_early")),
                 QStringLiteral("arrêtée tôt"));
    }

    void exportsNotesAndTheRescueImport() {
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const auto fr = [&](const char* action) {
            const db::AuditRow& r = first(rows_, action);
            return AuditText::changes(r.action, r.changes);
        };
        QCOMPARE(fr("export.pdf"),
                 QStringLiteral("Fichier : /tmp/progress.pdf; Rapport : rapport de progression"));
        QCOMPARE(fr("export.csv"), QStringLiteral("Fichier : /tmp/s.csv; Lignes : 60000"));
        QCOMPARE(fr("session.note"), QStringLiteral("Note : (vide) → tired"));
        QCOMPARE(fr("rescue.import"),
                 QStringLiteral("Exercice ajouté : oui; Séance perdue : n° 4; Fichier : "
                                "/tmp/r.rescue; Menée par : anna; Menée par un compte de ce "
                                "poste : oui; Échantillons : 1200; Sujet ajouté : non"));
        QCOMPARE(fr("config.change"), QStringLiteral("Texte de la configuration : a: 1 → a: 2"));
    }

    void accountsAndLoginsInTheDialogsWords() {
        const db::AuditRow& created = first(rows_, "account.create");
        QCOMPARE(AuditText::changes(created.action, created.changes),
                 QStringLiteral("Display name: Test Administrator; Role: administrator; User "
                                "name: root"));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        QCOMPARE(AuditText::changes(created.action, created.changes),
                 QStringLiteral("Nom affiché : Test Administrator; Rôle : administrateur; Nom "
                                "d'utilisateur : root"));
        std::vector<QString> failed;
        for (const db::AuditRow& r : rows_)
            if (r.action == "login.failed")
                failed.push_back(AuditText::changes(r.action, r.changes));
        QCOMPARE(failed.front(),
                 QStringLiteral("Raison : aucun compte de ce nom; Où : dans l'application"));
        QCOMPARE(failed[1],
                 QStringLiteral("Raison : mot de passe erroné; Où : en ligne de commande"));
        QCOMPARE(failed.back(),
                 QStringLiteral("Raison : compte bloqué; Où : en ligne de commande"));
        const db::AuditRow& lockout = first(rows_, "login.lockout");
        const QJsonObject o =
            QJsonDocument::fromJson(QByteArray::fromStdString(lockout.changes)).object();
        QCOMPARE(AuditText::changes(lockout.action, lockout.changes),
                 QStringLiteral("Tentatives échouées : 5; Bloqué jusqu'à : %1; Où : en ligne de "
                                "commande")
                     .arg(SessionText::localTime(
                         o.value(QStringLiteral("locked_until")).toString().toStdString(), true)));
        const db::AuditRow& disabled = first(rows_, "account.disable");
        QCOMPARE(AuditText::changes(disabled.action, disabled.changes),
                 QStringLiteral("Désactivé : non → oui"));
        QCOMPARE(AuditChangeText::value(QStringLiteral("reason"), QStringLiteral("disabled")),
                 QStringLiteral("compte désactivé"));
    }

    // An end row reads as History words its session's end, from the session's own cause, when
    // the session's stored text is the row's; otherwise the row's text as it is.
    void endReasonWordedFromTheSessionsOwnCause() {
        db::Database database((dir_.path() + QStringLiteral("/ends.sqlite")).toStdString());
        db::Connection& c = database.connection();
        const std::int64_t subject_id =
            db::SubjectRepository(c).add(subject(), PlantParams{}.limits);
        const db::SessionAudit who{db::AuditUser{}, "P-0042"};
        const auto session = [&](db::EndCause cause, const std::string& text,
                                 const std::string& recorded) {
            db::SessionStart start;
            start.subject_id = subject_id;
            start.exercise_name = "paper";
            start.controller_kind = "nn-itsm";
            start.backend = "sim";
            db::SessionRepository sessions(c);
            const std::int64_t id = sessions.begin(start);
            db::SessionEnd end;
            end.status = cause.code == db::EndCode::Completed ? db::SessionStatus::Completed
                                                              : db::SessionStatus::Aborted;
            end.end_reason = text;
            end.end_cause = cause;
            end.timing_json = "{}";
            end.metrics_json = "{}";
            sessions.finish(id, end);
            db::auditSessionEnd(c, who, id, db::toString(end.status), recorded, nullptr);
        };
        db::EndCause estop(db::EndCode::SafeState);
        estop.event_code = static_cast<int>(EventCode::EmergencyStop);
        estop.t = 12.4;
        const std::string estop_text = "emergency_stop at t = 12.400 s: emergency stop";
        session(estop, estop_text, estop_text);
        session(db::EndCause(db::EndCode::Completed), "completed", "not what the session says");
        const std::vector<db::AuditRow> rows = db::audit::list(c);
        AuditTableModel model;
        model.setRows(rows, readAuditEndCauses(c, rows));
        QCOMPARE(model.rowCount(), 2);
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const auto cell = [&](int row) {
            return model.index(row, AuditTableModel::Changes).data().toString();
        };
        QCOMPARE(cell(1), QStringLiteral("Fin : Arrêt d'urgence (à 00:12,4) : état sûr; État : "
                                         "interrompue (arrêt)"));
        QCOMPARE(cell(0), QStringLiteral("Fin : not what the session says; État : terminée"));
    }

    // A key or a value with no words yet reads as stored: nothing is hidden.
    void anUnknownKeyOrValueShowsAsStored() {
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const std::string json = R"({"future_key": {"old": 1.5, "new": 2}, "flag": true,
                                     "role": "auditor", "via": "web"})";
        QCOMPARE(AuditText::changes("some.future.action", json),
                 QStringLiteral("flag : oui; future_key : 1,5 → 2; Rôle : auditor; Où : web"));
        // The row's tooltip keeps the stored JSON for a technical reader.
        db::AuditRow row;
        row.action = "subject.archive";
        row.changes = R"({"archived":{"new":true,"old":false}})";
        AuditTableModel model;
        model.setRows({row});
        const QModelIndex cell = model.index(0, AuditTableModel::Changes);
        QCOMPARE(cell.data(Qt::DisplayRole).toString(), QStringLiteral("Archivé : non → oui"));
        QCOMPARE(cell.data(Qt::ToolTipRole).toString(), QString::fromStdString(row.changes));
    }

    // Each refusal code of the account service in the dialogs' words, with its figures.
    // verifies: RC-43
    void accountRefusalsInFrench() {
        using C = AccountProblemCode;
        QCOMPARE(AccountText::problem({C::PasswordTooShort, "anna", 6, 10}),
                 QStringLiteral("The password is too short: it needs at least 10 characters (it "
                                "has 6)."));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const std::vector<std::pair<AccountProblem, QString>> expected = {
            {{C::PasswordTooShort, "anna", 6, 10},
             QStringLiteral("Le mot de passe est trop court : il lui faut au moins 10 caractères "
                            "(il en a 6).")},
            {{C::PasswordIsUserName, "anna"},
             QStringLiteral("Le mot de passe ne doit pas être le nom d'utilisateur.")},
            {{C::UserNameForm, "a b", 0, 32},
             QStringLiteral("Le nom d'utilisateur « a b » ne convient pas : donnez de 1 à 32 "
                            "lettres, chiffres, points, tirets ou soulignés, sans espace.")},
            {{C::UserNameReserved, "before-accounts"},
             QStringLiteral("Le nom d'utilisateur « before-accounts » est réservé aux séances "
                            "d'avant les comptes : choisissez-en un autre.")},
            {{C::UserNameTaken, "bnoel"},
             QStringLiteral("Un compte nommé « bnoel » existe déjà : choisissez un autre nom "
                            "d'utilisateur.")},
            {{C::NoSuchAccount, "bnoel"},
             QStringLiteral("Il n'y a pas de compte nommé « bnoel ».")},
            {{C::DisableOwnAccount, "root"},
             QStringLiteral("Vous ne pouvez pas désactiver votre propre compte : un autre "
                            "administrateur le peut.")},
            {{C::FirstAdminExists},
             QStringLiteral("Le premier administrateur existe déjà (peut-être créé entre-temps "
                            "depuis une autre fenêtre) : connectez-vous ; un administrateur "
                            "ajoute les comptes suivants.")},
        };
        for (const auto& [problem, words] : expected)
            QCOMPARE(AccountText::problem(problem), words);
        // The policy's own codes, worded: the GUI never matches the service's English.
        QCOMPARE(AccountText::passwordProblems(QStringLiteral("anna"), QStringLiteral("ANNA")),
                 QStringList({QStringLiteral("Le mot de passe est trop court : il lui faut au "
                                             "moins 10 caractères (il en a 4)."),
                              expected[1].second}));
    }

    // The lock-out's answer says how long is left, in minutes, and until when.
    // verifies: RC-35 RC-43
    void lockOutSaysTheMinutesLeft() {
        accounts::LoginResult r;
        r.outcome = accounts::LoginOutcome::LockedOut;
        r.locked_until = std::chrono::system_clock::now() + std::chrono::minutes(4);
        r.minutes_left = 4;
        const QString until = AccountText::clockTime(*r.locked_until);
        QCOMPARE(AccountText::login(r),
                 QStringLiteral("Too many wrong passwords: this account is locked for 4 more "
                                "minutes, until %1.")
                     .arg(until));
        r.minutes_left = 1;
        QCOMPARE(AccountText::login(r),
                 QStringLiteral("Too many wrong passwords: this account is locked for 1 more "
                                "minute, until %1.")
                     .arg(until));
        QVERIFY(installTranslation(*qApp, QStringLiteral("fr")));
        const QString jusqu_a = AccountText::clockTime(*r.locked_until);  // "14:05" in French
        QCOMPARE(AccountText::login(r),
                 QStringLiteral("Trop de mots de passe erronés : ce compte est bloqué encore "
                                "1 minute, jusqu'à %1.")
                     .arg(jusqu_a));
        r.minutes_left = 4;
        QCOMPARE(AccountText::login(r),
                 QStringLiteral("Trop de mots de passe erronés : ce compte est bloqué encore "
                                "4 minutes, jusqu'à %1.")
                     .arg(jusqu_a));
    }

  private:
    QTemporaryDir dir_;
    std::vector<db::AuditRow> rows_;
};

}  // namespace exo::ui::test

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    exo::ui::test::AuditWordingTests tests;
    return QTest::qExec(&tests, argc, argv);
}

#include "test_audit_wording.moc"
