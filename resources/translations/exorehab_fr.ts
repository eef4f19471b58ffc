<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>AboutBox</name>
    <message>
        <location filename="../../ui/app/window/about_box.cpp" line="+62"/>
        <source>About ExoRehab</source>
        <translation>À propos d&apos;ExoRehab</translation>
    </message>
</context>
<context>
    <name>QMainWindow</name>
    <message>
        <location filename="../../ui/app/window/app_menus.cpp" line="+14"/>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Therapist&apos;s &amp;manual</source>
        <translation>&amp;Manuel du thérapeute</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;About ExoRehab</source>
        <translation>À &amp;propos d&apos;ExoRehab</translation>
    </message>
</context>
<context>
    <name>exo::ui</name>
    <message>
        <location filename="../../ui/app/window/about_box.cpp" line="-29"/>
        <source>Passive-motion rehabilitation sessions on a 2-DOF upper-limb exoskeleton.</source>
        <translation>Séances de rééducation en mobilisation passive sur un exosquelette du membre supérieur à 2 degrés de liberté.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The licence of ExoRehab itself is not decided yet: until it is, this copy is for evaluation within the project.</source>
        <translation>La licence d&apos;ExoRehab lui-même n&apos;est pas encore décidée : d&apos;ici là, cette copie sert à l&apos;évaluation au sein du projet.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Built with Qt %1, used under the GNU Lesser General Public License version 3 (LGPL-3.0): Qt&apos;s libraries are linked dynamically and may be replaced by the user; Qt&apos;s source is available from https://download.qt.io and from Debian.</source>
        <translation>Construit avec Qt %1, utilisé sous la licence publique générale limitée GNU version 3 (LGPL-3.0) : les bibliothèques de Qt sont liées dynamiquement et l&apos;utilisateur peut les remplacer ; le code source de Qt est disponible sur https://download.qt.io et chez Debian.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The other software this build relies on (its SOUP list), each under its own licence, shipped by Debian with its notices in /usr/share/doc/&lt;package&gt;/copyright:</source>
        <translation>Les autres logiciels dont dépend cette version (sa liste SOUP), chacun sous sa propre licence, fournis par Debian avec leurs mentions dans /usr/share/doc/&lt;paquet&gt;/copyright :</translation>
    </message>
    <message>
        <location filename="../../ui/app/window/manual_dialog.cpp" line="+28"/>
        <source>ExoRehab: the therapist&apos;s manual</source>
        <translation>ExoRehab : le manuel du thérapeute</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The manual is not installed with this copy of ExoRehab (it is /usr/share/doc/exorehab/therapist-manual.md in the package).</source>
        <translation>Le manuel n&apos;est pas installé avec cette copie d&apos;ExoRehab (dans le paquet, c&apos;est /usr/share/doc/exorehab/therapist-manual.md).</translation>
    </message>
</context>
<context>
    <name>exo::ui::AccountText</name>
    <message>
        <location filename="../../ui/app/accounts/account_requests.cpp" line="+50"/>
        <source>record the log-out</source>
        <translation>enregistrer la déconnexion</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>record the lock</source>
        <translation>enregistrer le verrouillage</translation>
    </message>
    <message>
        <location filename="../../ui/app/accounts/account_text.cpp" line="+13"/>
        <source>administrator</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>therapist</source>
        <translation>thérapeute</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The user name or the password is not right. Check them and try again.</source>
        <translation>Le nom d&apos;utilisateur ou le mot de passe n&apos;est pas le bon. Vérifiez-les et réessayez.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Too many wrong passwords: this account is locked for a few minutes.</source>
        <translation>Trop de mots de passe erronés : ce compte est bloqué pour quelques minutes.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Too many wrong passwords: this account is locked until %1.</source>
        <translation>Trop de mots de passe erronés : ce compte est bloqué jusqu&apos;à %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Too many wrong passwords: this account is locked for 1 more minute, until %1.</source>
        <translation>Trop de mots de passe erronés : ce compte est bloqué encore 1 minute, jusqu&apos;à %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Too many wrong passwords: this account is locked for %1 more minutes, until %2.</source>
        <translation>Trop de mots de passe erronés : ce compte est bloqué encore %1 minutes, jusqu&apos;à %2.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>This account is disabled. Ask an administrator.</source>
        <translation>Ce compte est désactivé. Adressez-vous à un administrateur.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The login was refused.</source>
        <translation>La connexion a été refusée.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The password is too short: it needs at least %1 characters (it has %2).</source>
        <translation>Le mot de passe est trop court : il lui faut au moins %1 caractères (il en a %2).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The password must not be the user name.</source>
        <translation>Le mot de passe ne doit pas être le nom d&apos;utilisateur.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The user name “%1” cannot be used: give 1 to %2 letters, digits, dots, hyphens or underscores, without spaces.</source>
        <translation>Le nom d&apos;utilisateur « %1 » ne convient pas : donnez de 1 à %2 lettres, chiffres, points, tirets ou soulignés, sans espace.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The user name “%1” is kept for the sessions from before accounts: choose another.</source>
        <translation>Le nom d&apos;utilisateur « %1 » est réservé aux séances d&apos;avant les comptes : choisissez-en un autre.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>An account named “%1” exists already: choose another user name.</source>
        <translation>Un compte nommé « %1 » existe déjà : choisissez un autre nom d&apos;utilisateur.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>There is no account named “%1”.</source>
        <translation>Il n&apos;y a pas de compte nommé « %1 ».</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>You cannot disable your own account: another administrator can.</source>
        <translation>Vous ne pouvez pas désactiver votre propre compte : un autre administrateur le peut.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The first administrator exists already (perhaps created meanwhile from another window): log in; an administrator adds the next accounts.</source>
        <translation>Le premier administrateur existe déjà (peut-être créé entre-temps depuis une autre fenêtre) : connectez-vous ; un administrateur ajoute les comptes suivants.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Needs the %1 role</source>
        <translation>Nécessite le rôle %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Refused: this needs the %1 role. Ask an administrator.</source>
        <translation>Refusé : cela nécessite le rôle %1. Adressez-vous à un administrateur.</translation>
    </message>
</context>
<context>
    <name>exo::ui::AccountsDialog</name>
    <message>
        <location filename="../../ui/app/accounts/accounts_dialog.cpp" line="+24"/>
        <source>disabled</source>
        <translation>désactivé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>locked until %1</source>
        <translation>bloqué jusqu&apos;à %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>active</source>
        <translation>actif</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ExoRehab: accounts</source>
        <translation>ExoRehab : comptes</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+8"/>
        <location line="+26"/>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+152"/>
        <source>User name</source>
        <translation>Nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location line="-34"/>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+36"/>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+4"/>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>e.g. bnoel</source>
        <translation>p. ex. bnoel</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+26"/>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="-2"/>
        <source>Display name</source>
        <translation>Nom affiché</translation>
    </message>
    <message>
        <location line="-25"/>
        <source>e.g. Bruno Noël</source>
        <translation>p. ex. Bruno Noël</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+20"/>
        <source>New password</source>
        <translation>Nouveau mot de passe</translation>
    </message>
    <message>
        <location line="-19"/>
        <location line="+20"/>
        <source>Password again</source>
        <translation>Mot de passe (confirmation)</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Add the account</source>
        <translation>Ajouter le compte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set this password for the selected account</source>
        <translation>Donner ce mot de passe au compte sélectionné</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Disable the selected account</source>
        <translation>Désactiver le compte sélectionné</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A disabled account cannot log in; the audit trail keeps its name.</source>
        <translation>Un compte désactivé ne peut plus se connecter ; le journal d&apos;audit garde son nom.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Close</source>
        <translation>Fermer</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>The accounts cannot be read: %1</source>
        <translation>Les comptes ne peuvent pas être lus : %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Type the new password.</source>
        <translation>Saisissez le nouveau mot de passe.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The two passwords are not the same.</source>
        <translation>Les deux mots de passe ne sont pas identiques.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saving…</source>
        <translation>Enregistrement…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Not done: %1</source>
        <translation>Non effectué : %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Type the new account&apos;s user name and display name.</source>
        <translation>Saisissez le nom d&apos;utilisateur et le nom affiché du nouveau compte.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Account %1 added.</source>
        <translation>Compte %1 ajouté.</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+13"/>
        <source>Select the account in the table first.</source>
        <translation>Sélectionnez d&apos;abord le compte dans le tableau.</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>New password set for %1.</source>
        <translation>Nouveau mot de passe défini pour %1.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Account %1 disabled.</source>
        <translation>Compte %1 désactivé.</translation>
    </message>
</context>
<context>
    <name>exo::ui::AssessmentChoice</name>
    <message>
        <location filename="../../ui/app/session/assessment_choice.cpp" line="+10"/>
        <source>Passive stretch assessment</source>
        <translation>Évaluation par étirement passif</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Slow and fast passive stretches of each joint: measures the arm&apos;s stiffness, damping and reflex resistance</source>
        <translation>Étirements passifs lents et rapides de chaque articulation : mesure la raideur, l&apos;amortissement et la résistance réflexe du bras</translation>
    </message>
</context>
<context>
    <name>exo::ui::AuditChangeText</name>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="-67"/>
        <source>Archived</source>
        <translation>Archivé</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Shoulder motion</source>
        <translation>Mouvement de l&apos;épaule</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Elbow motion</source>
        <translation>Mouvement du coude</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Starting weights</source>
        <translation>Paramètres de départ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Starting weights&apos; version</source>
        <translation>Version des paramètres de départ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session time</source>
        <translation>Temps de séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercise time</source>
        <translation>Temps d&apos;exercice</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time in the phase</source>
        <translation>Temps dans la phase</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stopped by</source>
        <translation>Arrêtée par</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Event</source>
        <translation>Événement</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How it ended</source>
        <translation>Fin</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Learned in session</source>
        <translation>Appris lors de la séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Note</source>
        <translation>Note</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rows</source>
        <translation>Lignes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Report</source>
        <translation>Rapport</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lost session</source>
        <translation>Séance perdue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>Échantillons</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Subject added</source>
        <translation>Sujet ajouté</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercise added</source>
        <translation>Exercice ajouté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run by</source>
        <translation>Menée par</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run by an account of this station</source>
        <translation>Menée par un compte de ce poste</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Configuration text</source>
        <translation>Texte de la configuration</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Disabled</source>
        <translation>Désactivé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where</source>
        <translation>Où</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reason</source>
        <translation>Raison</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Failed attempts</source>
        <translation>Tentatives échouées</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Locked until</source>
        <translation>Bloqué jusqu&apos;à</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>(none)</source>
        <translation>(aucun)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>(empty)</source>
        <translation>(vide)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>A %1, B %2, ω %3 rad/s, φ %4</source>
        <translation>A %1, B %2, ω %3 rad/s, φ %4</translation>
    </message>
    <message>
        <location line="+12"/>
        <location filename="../../ui/report/session_text.cpp" line="+38"/>
        <source>SocketCAN %1</source>
        <translation>SocketCAN %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>wrong password</source>
        <translation>mot de passe erroné</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no account of that name</source>
        <translation>aucun compte de ce nom</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>account locked out</source>
        <translation>compte bloqué</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>account disabled</source>
        <translation>compte désactivé</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>moving to the start position</source>
        <translation>mise en position de départ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>returning to rest</source>
        <translation>retour au repos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the exercise</source>
        <translation>l&apos;exercice</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the therapist</source>
        <translation>le thérapeute</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the application: the recording failed</source>
        <translation>l&apos;application : l&apos;enregistrement a échoué</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the application: its window stopped responding</source>
        <translation>l&apos;application : sa fenêtre ne répondait plus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the application: it was closed during the session</source>
        <translation>l&apos;application : elle a été fermée pendant la séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the assessment: its last stretch was done</source>
        <translation>l&apos;évaluation : son dernier étirement était fait</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>stop asked</source>
        <translation>arrêt demandé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>emergency stop</source>
        <translation>arrêt d&apos;urgence</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>change of state</source>
        <translation>changement d&apos;état</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>in the application</source>
        <translation>dans l&apos;application</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>on the command line</source>
        <translation>en ligne de commande</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>#%1</source>
        <translation>n° %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none (learning from zero)</source>
        <translation>aucun (apprentissage depuis zéro)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>learned set, record %1</source>
        <translation>jeu appris, enregistrement %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>progress report</source>
        <translation>rapport de progression</translation>
    </message>
</context>
<context>
    <name>exo::ui::AuditPage</name>
    <message>
        <location filename="../../ui/app/audit/audit_page.cpp" line="+28"/>
        <source>Audit</source>
        <translation>Audit</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Audit trail</source>
        <translation>Journal d&apos;audit</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Subject code</source>
        <translation>Code du sujet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>subject code</source>
        <translation>code du sujet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>User name</source>
        <translation>Nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>user name</source>
        <translation>nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Since</source>
        <translation>Depuis le</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>First day shown</source>
        <translation>Premier jour affiché</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Verify chain</source>
        <translation>Vérifier la chaîne</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check every row&apos;s hash and its link to the row before: any row changed or removed since it was written is found.</source>
        <translation>Vérifie l&apos;empreinte de chaque ligne et son lien avec la précédente : toute ligne modifiée ou supprimée depuis son écriture est détectée.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Subject</source>
        <translation>Sujet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>User</source>
        <translation>Utilisateur</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>The audit trail cannot be read: %1</source>
        <translation>Le journal d&apos;audit ne peut pas être lu : %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Verifying the chain…</source>
        <translation>Vérification de la chaîne…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The chain could not be verified: %1</source>
        <translation>La chaîne n&apos;a pas pu être vérifiée : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::AuditTableModel</name>
    <message>
        <location filename="../../ui/app/audit/audit_table_model.cpp" line="+61"/>
        <source>Row</source>
        <translation>Ligne</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time</source>
        <translation>Heure</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>User</source>
        <translation>Utilisateur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Concerns</source>
        <translation>Concerne</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>What changed</source>
        <translation>Modifications</translation>
    </message>
</context>
<context>
    <name>exo::ui::AuditText</name>
    <message>
        <location filename="../../ui/app/audit/audit_text.cpp" line="+39"/>
        <source>Logged in</source>
        <translation>Connexion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Login refused</source>
        <translation>Connexion refusée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Account locked out</source>
        <translation>Compte bloqué</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Logged out</source>
        <translation>Déconnexion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Screen locked</source>
        <translation>Écran verrouillé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject added</source>
        <translation>Sujet ajouté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject edited</source>
        <translation>Sujet modifié</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject archived</source>
        <translation>Sujet archivé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject unarchived</source>
        <translation>Sujet désarchivé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject removed (addition undone)</source>
        <translation>Sujet retiré (ajout annulé)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exercise created</source>
        <translation>Exercice créé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exercise edited</source>
        <translation>Exercice modifié</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exercise removed (creation undone)</source>
        <translation>Exercice retiré (création annulée)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session started</source>
        <translation>Séance démarrée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session paused</source>
        <translation>Séance mise en pause</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session resumed</source>
        <translation>Séance reprise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session stopped</source>
        <translation>Séance arrêtée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Emergency stop</source>
        <translation>Arrêt d&apos;urgence</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session aborted</source>
        <translation>Séance interrompue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session ended</source>
        <translation>Séance terminée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session note written</source>
        <translation>Note de séance écrite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Learned weights saved</source>
        <translation>Paramètres appris enregistrés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Learned weights reused</source>
        <translation>Paramètres appris réutilisés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF report exported</source>
        <translation>Rapport PDF exporté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV exported</source>
        <translation>CSV exporté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JSON exported</source>
        <translation>JSON exporté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rescued log imported</source>
        <translation>Journal de secours importé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Account created</source>
        <translation>Compte créé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Account disabled</source>
        <translation>Compte désactivé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Password changed</source>
        <translation>Mot de passe changé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Configuration changed</source>
        <translation>Configuration modifiée</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>session #%1</source>
        <translation>séance n° %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>subject %1</source>
        <translation>sujet %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>exercise %1</source>
        <translation>exercice %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>account %1</source>
        <translation>compte %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>report %1</source>
        <translation>rapport %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>configuration %1</source>
        <translation>configuration %1</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>%1: %2 → %3</source>
        <translation>%1 : %2 → %3</translation>
    </message>
    <message>
        <location line="-19"/>
        <location line="+9"/>
        <location line="+4"/>
        <location line="+2"/>
        <location line="+2"/>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location line="-102"/>
        <location line="+86"/>
        <source>learned weights v%1</source>
        <translation>paramètres appris v%1</translation>
    </message>
    <message>
        <location line="-85"/>
        <source>learned weights, record %1</source>
        <translation>paramètres appris, enregistrement %1</translation>
    </message>
    <message>
        <location line="+110"/>
        <source>The audit trail is intact: all %1 rows checked, none changed or removed.</source>
        <translation>Le journal d&apos;audit est intact : les %1 lignes ont été vérifiées, aucune n&apos;a été modifiée ni supprimée.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The audit trail has been changed: row %1 does not match what was recorded. Rows from there on cannot be trusted.</source>
        <translation>Le journal d&apos;audit a été modifié : la ligne %1 ne correspond pas à ce qui a été enregistré. Les lignes à partir de celle-ci ne sont plus fiables.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The audit trail has been changed: its last rows were removed (it ends before the last row recorded).</source>
        <translation>Le journal d&apos;audit a été modifié : ses dernières lignes ont été supprimées (il s&apos;arrête avant la dernière ligne enregistrée).</translation>
    </message>
</context>
<context>
    <name>exo::ui::ControllerText</name>
    <message>
        <location filename="../../ui/report/controller_text.cpp" line="+6"/>
        <source>Adaptive neural network (NN-ITSM)</source>
        <translation>Réseau de neurones adaptatif (NN-ITSM)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robust adaptive (Berghuis)</source>
        <translation>Adaptatif robuste (Berghuis)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robust, fixed model (Berghuis)</source>
        <translation>Robuste, modèle fixe (Berghuis)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive model (Slotine-Li)</source>
        <translation>Modèle adaptatif (Slotine-Li)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fixed gains (PD)</source>
        <translation>Gains fixes (PD)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Assessment (fixed gains, learns nothing)</source>
        <translation>Évaluation (gains fixes, n&apos;apprend rien)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Learns the patient&apos;s arm during the session, and the next session can start from what it learned: the default.</source>
        <translation>Apprend le bras du patient pendant la séance, et la séance suivante peut partir de ce qu&apos;il a appris : le choix par défaut.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Adapts a model of the arm and stays robust to what the model misses; for comparison.</source>
        <translation>Adapte un modèle du bras et reste robuste à ce que le modèle ignore ; pour comparaison.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Follows the arm&apos;s model as it is, robust to what it misses; for comparison.</source>
        <translation>Suit le modèle du bras tel quel, robuste à ce qu&apos;il ignore ; pour comparaison.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adapts the parameters of a model of the arm; for comparison.</source>
        <translation>Adapte les paramètres d&apos;un modèle du bras ; pour comparaison.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A fixed spring and damper towards the target, with the arm&apos;s weight carried; learns nothing.</source>
        <translation>Un ressort et un amortisseur fixes vers la cible, la pesanteur du bras compensée ; n&apos;apprend rien.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Moves the arm slowly through its range to measure its stiffness; learns nothing.</source>
        <translation>Mobilise lentement le bras dans son amplitude pour mesurer sa raideur ; n&apos;apprend rien.</translation>
    </message>
</context>
<context>
    <name>exo::ui::DeviceHomingPanel</name>
    <message>
        <location filename="../../ui/app/device/device_homing_panel.cpp" line="+23"/>
        <source>Homed: the arm is at its rest posture, sessions may start.</source>
        <translation>Référencé : le bras est en position de repos, les séances peuvent commencer.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>NOT homed: %1. Nothing else moves: sessions on these drives are refused until a homing succeeds.</source>
        <translation>NON référencé : %1. Rien d&apos;autre ne bouge : les séances sur ces variateurs sont refusées jusqu&apos;à un référencement réussi.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>After each power-on of the drives, with no patient attached: each joint moves to its limit switch to find its zero, then the arm to its rest posture. The emulated bench powers up when ExoRehab starts.</source>
        <translation>Après chaque mise sous tension des variateurs, sans patient installé : chaque articulation va jusqu&apos;à son fin de course pour trouver son zéro, puis le bras va en position de repos. Le banc émulé est mis sous tension au démarrage d&apos;ExoRehab.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Emulated CAN bench</source>
        <translation>Banc CAN émulé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CAN interface can0</source>
        <translation>Interface CAN can0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Home the device…</source>
        <translation>Référencer l&apos;appareil…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the homing</source>
        <translation>Arrêter le référencement</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Home:</source>
        <translation>Référencer :</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Checking that you may home this device…</source>
        <translation>Vérification de vos droits pour référencer cet appareil…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Not homed: %1</source>
        <translation>Non référencé : %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Is the device empty?</source>
        <translation>L&apos;appareil est-il vide ?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Homing moves each joint to its limit switch, then the arm to its rest posture.

Is the device empty, with no patient attached?</source>
        <translation>Le référencement amène chaque articulation à son fin de course, puis le bras en position de repos.

L&apos;appareil est-il vide, sans patient installé ?</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The device is empty: home it</source>
        <translation>L&apos;appareil est vide : référencer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Not homed: not confirmed, nothing moved.</source>
        <translation>Non référencé : non confirmé, rien n&apos;a bougé.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Homing: each joint to its limit switch, then the arm to rest. Keep clear of the device…</source>
        <translation>Référencement : chaque articulation jusqu&apos;à son fin de course, puis le bras au repos. Tenez-vous à l&apos;écart de l&apos;appareil…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The homing could not start: %1</source>
        <translation>Le référencement n&apos;a pas pu démarrer : %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1
The record could not be kept: %2</source>
        <translation>%1
L&apos;enregistrement n&apos;a pas pu être conservé : %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::DevicePage</name>
    <message>
        <location filename="../../ui/app/device/device_page.cpp" line="+28"/>
        <source>unknown</source>
        <translation>inconnu</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the emulated CAN bench</source>
        <translation>le banc CAN émulé</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the CAN interface %1</source>
        <translation>l&apos;interface CAN %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>in the application&apos;s dialog</source>
        <translation>dans la boîte de dialogue de l&apos;application</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>at the command line&apos;s question</source>
        <translation>à la question de la ligne de commande</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on the command line (--no-patient)</source>
        <translation>sur la ligne de commande (--no-patient)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>when a session was started with --home</source>
        <translation>lors d&apos;une séance lancée avec --home</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Station: %1</source>
        <translation>Poste : %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Commissioning</source>
        <translation>Mise en service</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A session is running: home the device once it has ended, with the patient out.</source>
        <translation>Une séance est en cours : référencez l&apos;appareil après sa fin, le patient désinstallé.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The station check is running: home the device once it is done.</source>
        <translation>La vérification du poste est en cours : référencez l&apos;appareil une fois terminée.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Station check</source>
        <translation>Vérification du poste</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Before the patient is strapped in: a 10 s check of this computer&apos;s timing and real-time set-up and, with a CAN interface, of the interface and the drives (nothing is moved). It runs at login, and here on demand. What it finds never prevents a session.</source>
        <translation>Avant d&apos;installer le patient : une vérification de 10 s de la régularité de cet ordinateur et de sa configuration temps réel et, avec une interface CAN, de l&apos;interface et des variateurs (rien ne bouge). Elle se fait à la connexion, et ici à la demande. Ce qu&apos;elle trouve n&apos;empêche jamais une séance.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>This computer only (no CAN)</source>
        <translation>Cet ordinateur seul (sans CAN)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Emulated CAN bench</source>
        <translation>Banc CAN émulé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CAN interface can0</source>
        <translation>Interface CAN can0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check the station</source>
        <translation>Vérifier le poste</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Check with:</source>
        <translation>Vérifier avec :</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>The device is being homed (Device page): a session may start once it is done, with the patient attached at rest.</source>
        <translation>L&apos;appareil est en cours de référencement (page Appareil) : une séance pourra commencer ensuite, le patient installé au repos.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The station check is running (Device page, about %1 s): a session may start once it is done.</source>
        <translation>La vérification du poste est en cours (page Appareil, environ %1 s) : une séance pourra démarrer ensuite.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>The station&apos;s records cannot be read: %1</source>
        <translation>Les enregistrements du poste ne peuvent pas être lus : %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>This station has no commissioning record: commission the device, with no patient attached, before its first session.</source>
        <translation>Ce poste n&apos;a aucune mise en service enregistrée : mettez l&apos;appareil en service, sans patient installé, avant sa première séance.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Last commissioning: %1, on %2</source>
        <translation>Dernière mise en service : %1, sur %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Result: homed, both drives ready</source>
        <translation>Résultat : origine prise, les deux variateurs prêts</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Result: NOT completed: %1</source>
        <translation>Résultat : NON terminée : %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drives: shoulder serial %1, elbow serial %2</source>
        <translation>Variateurs : épaule n° de série %1, coude n° de série %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Nobody was in the device: confirmed %1</source>
        <translation>Personne n&apos;était dans l&apos;appareil : confirmé %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>This station has not been checked yet.</source>
        <translation>Ce poste n&apos;a pas encore été vérifié.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Last check: %1%2</source>
        <translation>Dernière vérification : %1%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, with %1</source>
        <translation>, avec %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Timing: wake-up latency %1 µs (99th percentile); the longest hold-up of the loop %2 ms</source>
        <translation>Régularité : latence de réveil %1 µs (99e centile) ; la plus longue retenue de la boucle %2 ms</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Real-time scheduling: in effect (priority %1)</source>
        <translation>Ordonnancement temps réel : actif (priorité %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real-time scheduling: NOT in effect</source>
        <translation>Ordonnancement temps réel : NON actif</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The control loop&apos;s memory: locked</source>
        <translation>Mémoire de la boucle de commande : verrouillée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The control loop&apos;s memory: NOT locked</source>
        <translation>Mémoire de la boucle de commande : NON verrouillée</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Nothing found: the station is ready for a session.</source>
        <translation>Rien à signaler : le poste est prêt pour une séance.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Found (a session may still start):</source>
        <translation>Constaté (une séance peut tout de même démarrer) :</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>To get real-time scheduling, %1</source>
        <translation>Pour obtenir l&apos;ordonnancement temps réel, %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The device is being homed: check the station once it is done.</source>
        <translation>L&apos;appareil est en cours de référencement : vérifiez le poste une fois terminé.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A session is running: check the station once it has ended.</source>
        <translation>Une séance est en cours : vérifiez le poste une fois qu&apos;elle sera finie.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Checking the station (about %1 s): no session starts meanwhile…</source>
        <translation>Vérification du poste (environ %1 s) : aucune séance ne démarre d&apos;ici là…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The station check could not run: %1</source>
        <translation>La vérification du poste n&apos;a pas pu se faire : %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The check ran but could not be kept in the database: %1</source>
        <translation>La vérification s&apos;est faite mais n&apos;a pas pu être conservée dans la base de données : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::DriveState</name>
    <message>
        <location filename="../../ui/app/session/drive_state_text.cpp" line="+11"/>
        <location line="+16"/>
        <source>not ready</source>
        <translation>pas prêt</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>off</source>
        <translation>arrêté</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ready (no torque)</source>
        <translation>prêt (sans couple)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>switched on (no torque)</source>
        <translation>sous tension (sans couple)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>enabled</source>
        <translation>actif</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>quick stop</source>
        <translation>arrêt rapide</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stopping on a fault</source>
        <translation>arrêt sur défaut</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FAULT</source>
        <translation>DÉFAUT</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>shoulder: %1 · elbow: %2</source>
        <translation>épaule : %1 · coude : %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::EditCommands</name>
    <message>
        <location filename="../../ui/app/common/edit_commands.cpp" line="+27"/>
        <source>nobody is logged in</source>
        <translation>personne n&apos;est connecté</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Add subject %1</source>
        <translation>Ajout du sujet %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Edit subject %1</source>
        <translation>Modification du sujet %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Archive subject %1</source>
        <translation>Archivage du sujet %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unarchive subject %1</source>
        <translation>Désarchivage du sujet %1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Add exercise %1</source>
        <translation>Ajout de l&apos;exercice %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::EventClockText</name>
    <message>
        <location filename="../../ui/report/event_clock_text.cpp" line="+24"/>
        <source>approach</source>
        <comment>the move to the start position, before its elapsed time</comment>
        <translation>approche</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>pause</source>
        <comment>a pause, before its elapsed time</comment>
        <translation>pause</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>return</source>
        <comment>the return to rest, before its elapsed time</comment>
        <translation>retour</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %2</source>
        <comment>a phase and the time since it began</comment>
        <translation>%1 %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::EventText</name>
    <message>
        <location filename="../../ui/report/event_text.cpp" line="+25"/>
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Moving the arm to the start position</source>
        <translation>Déplacement du bras vers la position de départ</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+3"/>
        <source>Resumed</source>
        <translation>Reprise</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Exercise started</source>
        <translation>Exercice commencé</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Paused</source>
        <translation>En pause</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exercise finished: returning to rest</source>
        <translation>Exercice terminé : retour au repos</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stopped: returning to rest</source>
        <translation>Arrêté : retour au repos</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session completed: the arm is at rest</source>
        <translation>Séance terminée : le bras est au repos</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+2"/>
        <source>Session ended early: the arm is back at rest</source>
        <translation>Séance terminée avant la fin : le bras est revenu au repos</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Invalid joint position measured (not a number)</source>
        <translation>Position articulaire mesurée invalide (pas un nombre)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalid joint velocity measured (not a number)</source>
        <translation>Vitesse articulaire mesurée invalide (pas un nombre)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalid desired position (not a number)</source>
        <translation>Position de consigne invalide (pas un nombre)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalid torque from the controller (not a number)</source>
        <translation>Couple du contrôleur invalide (pas un nombre)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invalid value (not a number)</source>
        <translation>Valeur invalide (pas un nombre)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Drive fault (%1)</source>
        <translation>Défaut du variateur (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drive fault</source>
        <translation>Défaut du variateur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, error code 0x%2</source>
        <translation>%1, code d&apos;erreur 0x%2</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Safe state: the drives were not enabled, the brakes stayed on</source>
        <translation>État sûr : les variateurs n&apos;ont pas été activés, les freins sont restés serrés</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safe state: current off at once, amplifiers off, brakes commanded on (holding after %1 ms)</source>
        <translation>État sûr : courant coupé immédiatement, amplificateurs coupés, freins commandés (serrés après %1 ms)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Safe state: no current, amplifiers off, brakes on</source>
        <translation>État sûr : courant nul, amplificateurs coupés, freins serrés</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drives enabled and brakes released after %1 ms: the arm is held</source>
        <translation>Variateurs activés et freins desserrés après %1 ms : le bras est maintenu</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The controller carries the arm on its own</source>
        <translation>Le contrôleur porte le bras seul</translation>
    </message>
    <message>
        <location line="-32"/>
        <location line="+10"/>
        <source>Stopped by the therapist</source>
        <translation>Arrêté par le thérapeute</translation>
    </message>
    <message>
        <location line="-52"/>
        <source>Session stopped: the arm is at rest</source>
        <translation>Séance arrêtée : le bras est au repos</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Stopped by the application: the recording failed</source>
        <translation>Arrêtée par l&apos;application : l&apos;enregistrement a échoué</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stopped by the application: its window stopped responding</source>
        <translation>Arrêtée par l&apos;application : sa fenêtre ne répondait plus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stopped by the application: it was closed during the session</source>
        <translation>Arrêtée par l&apos;application : elle a été fermée pendant la séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Assessment finished: returning to rest</source>
        <translation>Évaluation finie : retour au repos</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>The session could not start: %1</source>
        <translation>La séance n&apos;a pas pu démarrer : %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The arm moved %1° before the approach began (limit %2°): the planned approach no longer starts where it is</source>
        <translation>Le bras a bougé de %1° avant le début de l&apos;approche (limite %2°) : l&apos;approche prévue ne part plus de là où il est</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 beyond its range of motion: %2° (limit %3°)</source>
        <translation>%1 au-delà de son amplitude : %2° (limite %3°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 too fast: %2°/s (limit %3°/s)</source>
        <translation>%1 trop rapide : %2°/s (limite %3°/s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Torque at the motor&apos;s limit for %1 cycles in a row (limit %2)</source>
        <translation>Couple à la limite du moteur pendant %1 cycles d&apos;affilée (limite %2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 off its path by %2° (limit %3°)</source>
        <translation>%1 écarté de sa trajectoire de %2° (limite %3°)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Control cycles missed their deadline</source>
        <translation>Des cycles de commande ont manqué leur échéance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The application did not answer for %1 s (limit %2 s)</source>
        <translation>L&apos;application n&apos;a pas répondu pendant %1 s (limite %2 s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+111"/>
        <source>Emergency stop</source>
        <translation>Arrêt d&apos;urgence</translation>
    </message>
    <message>
        <location line="-109"/>
        <location line="+30"/>
        <source>%1: %2</source>
        <comment>a stall, then what to do</comment>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>The control loop was held for %1 ms (warning above %2 ms)</source>
        <translation>La boucle de commande a été bloquée %1 ms (alerte au-delà de %2 ms)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The control loop was held for %1 ms (limit %2 ms)</source>
        <translation>La boucle de commande a été bloquée %1 ms (limite %2 ms)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 % of the last second&apos;s control deadlines were missed (limit %2 %)</source>
        <translation>%1 % des échéances de commande de la dernière seconde ont été manquées (limite %2 %)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The application window stopped responding for %1 s (limit %2 s)</source>
        <translation>La fenêtre de l&apos;application a cessé de répondre pendant %1 s (limite %2 s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Samples were not recorded</source>
        <translation>Des échantillons n&apos;ont pas été enregistrés</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The recording failed</source>
        <translation>L&apos;enregistrement a échoué</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the computer was busy; close other programs, and run the station check on the Device page to see whether real-time scheduling is in effect</source>
        <translation>l&apos;ordinateur était occupé ; fermez les autres programmes et lancez la vérification du poste (page Appareil) pour savoir si l&apos;ordonnancement temps réel est en vigueur</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 stalls of the control loop from %2 to %3, the longest %4 ms</source>
        <translation>%1 blocages de la boucle de commande de %2 à %3, le plus long %4 ms</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>at %1 of %2</source>
        <comment>the exercise time delivered, then planned</comment>
        <translation>à %1 sur %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Completed</source>
        <translation>Terminée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (at %2): safe state</source>
        <translation>%1 (à %2) : état sûr</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ended early: %1 (at %2); the arm was returned to rest</source>
        <translation>Fin anticipée : %1 (à %2) ; le bras a été ramené au repos</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stopped by the therapist %1; the arm was returned to rest</source>
        <translation>Arrêtée par le thérapeute %1 ; le bras a été ramené au repos</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ended early: the recording failed</source>
        <translation>Fin anticipée : l&apos;enregistrement a échoué</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ended early: the recording failed, %1; the arm was returned to rest</source>
        <translation>Fin anticipée : l&apos;enregistrement a échoué, %1 ; le bras a été ramené au repos</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ended early: the application window stopped responding, %1; the arm was returned to rest</source>
        <translation>Fin anticipée : la fenêtre de l&apos;application ne répondait plus, %1 ; le bras a été ramené au repos</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ended early: the application was closed during the session, %1; the arm was returned to rest</source>
        <translation>Fin anticipée : l&apos;application a été fermée pendant la séance, %1 ; le bras a été ramené au repos</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The session could not start or its runtime failed</source>
        <translation>La séance n&apos;a pas pu démarrer ou son exécution a échoué</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Interrupted: the program ended while the session ran; the log is kept up to t = %1 s</source>
        <translation>Interrompue : le programme s&apos;est arrêté pendant la séance ; l&apos;enregistrement est conservé jusqu&apos;à t = %1 s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The display skipped 1 sample; the recording is complete</source>
        <translation>L&apos;affichage a sauté 1 échantillon ; l&apos;enregistrement est complet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The display skipped %1 samples; the recording is complete</source>
        <translation>L&apos;affichage a sauté %1 échantillons ; l&apos;enregistrement est complet</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Therapist</source>
        <translation>Thérapeute</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start refused</source>
        <translation>Démarrage refusé</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Timing warning</source>
        <translation>Alerte de cadence</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Timing stop</source>
        <translation>Arrêt de cadence</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Window stop</source>
        <translation>Arrêt (fenêtre)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recording</source>
        <translation>Enregistrement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Safety trip</source>
        <translation>Déclenchement de sécurité</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Other</source>
        <translation>Autre</translation>
    </message>
</context>
<context>
    <name>exo::ui::ExerciseCheck</name>
    <message>
        <location filename="../../ui/app/exercises/exercise_check.cpp" line="+32"/>
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The duration must be a positive number of seconds.</source>
        <translation>La durée doit être un nombre de secondes positif.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the centre A, the amplitude B, the frequency omega and the phase phi must be numbers.</source>
        <translation>%1 : le centre A, l&apos;amplitude B, la fréquence oméga et la phase phi doivent être des nombres.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: the frequency omega must be zero or positive; use the phase phi to shift the motion.</source>
        <translation>%1 : la fréquence oméga doit être nulle ou positive ; utilisez la phase phi pour décaler le mouvement.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the exercise reaches %2 but %3&apos;s allowed range ends at %4.</source>
        <translation>%1 : l&apos;exercice atteint %2 mais la plage autorisée de %3 s&apos;arrête à %4.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the exercise reaches %2 but the device&apos;s range ends at %3.</source>
        <translation>%1 : l&apos;exercice atteint %2 mais la plage de l&apos;appareil s&apos;arrête à %3.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the exercise goes down to %2 but %3&apos;s allowed range starts at %4.</source>
        <translation>%1 : l&apos;exercice descend à %2 mais la plage autorisée de %3 commence à %4.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the exercise goes down to %2 but the device&apos;s range starts at %3.</source>
        <translation>%1 : l&apos;exercice descend à %2 mais la plage de l&apos;appareil commence à %3.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: the peak speed is %2 rad/s (%3°/s), above the device&apos;s speed limit of %4 rad/s (%5°/s). Lower the amplitude B or the frequency omega.</source>
        <translation>%1 : la vitesse maximale est de %2 rad/s (%3°/s), au-delà de la limite de vitesse de l&apos;appareil, %4 rad/s (%5°/s). Réduisez l&apos;amplitude B ou la fréquence oméga.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: the peak acceleration is %2 rad/s², above the device&apos;s acceleration limit of %3 rad/s². Lower the frequency omega or the amplitude B.</source>
        <translation>%1 : l&apos;accélération maximale est de %2 rad/s², au-delà de la limite d&apos;accélération de l&apos;appareil, %3 rad/s². Réduisez la fréquence oméga ou l&apos;amplitude B.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 to %2</source>
        <translation>de %1 à %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the start position %2 is outside %3&apos;s allowed range (%4).</source>
        <translation>%1 : la position de départ %2 est hors de la plage autorisée de %3 (%4).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the start position %2 is outside the device&apos;s range (%3).</source>
        <translation>%1 : la position de départ %2 est hors de la plage de l&apos;appareil (%3).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the exercise is outside the device&apos;s limits.</source>
        <translation>%1 : l&apos;exercice sort des limites de l&apos;appareil.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Another exercise already has this name: choose another.</source>
        <translation>Un autre exercice porte déjà ce nom : choisissez-en un autre.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give the exercise a name of 1 to %1 characters.</source>
        <translation>Donnez à l&apos;exercice un nom de 1 à %1 caractères.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: the ramp-in of %2 s is too short: the motion would rise faster than the device&apos;s speed or acceleration limit allows.</source>
        <translation>%1 : la montée progressive de %2 s est trop courte : le mouvement croîtrait plus vite que ne le permet la limite de vitesse ou d&apos;accélération de l&apos;appareil.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The ramp-in must be shorter than the duration (%1 s).</source>
        <translation>La montée progressive doit être plus courte que la durée (%1 s).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The ramp-in must be 0 s (none) or more.</source>
        <translation>La montée progressive doit être de 0 s (aucune) ou plus.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Make the ramp-in longer (at least %1 s).</source>
        <translation>Allongez la montée progressive (au moins %1 s).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1&apos;s allowed range</source>
        <translation>la plage autorisée de %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the device&apos;s range (no subject chosen)</source>
        <translation>la plage de l&apos;appareil (aucun sujet choisi)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fits %1 and the device&apos;s speed and acceleration limits.</source>
        <translation>Compatible avec %1 et avec les limites de vitesse et d&apos;accélération de l&apos;appareil.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Does not fit %1 or the device&apos;s limits:</source>
        <translation>Incompatible avec %1 ou avec les limites de l&apos;appareil :</translation>
    </message>
</context>
<context>
    <name>exo::ui::ExerciseEditor</name>
    <message>
        <location filename="../../ui/app/exercises/exercise_editor.cpp" line="+27"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Exercise name</source>
        <translation>Nom de l&apos;exercice</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>e.g. slow elbow flexion</source>
        <translation>p. ex. flexion lente du coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Duration in seconds</source>
        <translation>Durée en secondes</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ramp-in in seconds</source>
        <translation>Montée progressive en secondes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seconds over which the motion grows from rest to its full amplitude</source>
        <translation>Secondes pendant lesquelles le mouvement passe du repos à sa pleine amplitude</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercise notes</source>
        <translation>Notes sur l&apos;exercice</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="-250"/>
        <location filename="../../ui/app/exercises/exercise_editor.cpp" line="+6"/>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../ui/app/exercises/exercise_editor.cpp" line="+1"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../ui/app/exercises/exercise_editor.cpp" line="+1"/>
        <source>Ramp-in</source>
        <translation>Montée progressive</translation>
    </message>
    <message>
        <location filename="../../ui/app/exercises/exercise_editor.cpp" line="+1"/>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Each joint follows q(t) = A + B sin(ω t + φ).</source>
        <translation>Chaque articulation suit q(t) = A + B sin(ω t + φ).</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>shoulder %1, elbow %2</source>
        <translation>épaule %1, coude %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Starts at rest at %1, then moves onto the motion.</source>
        <translation>Part du repos à %1, puis rejoint le mouvement.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Starts where the motion begins: %1.</source>
        <translation>Part du début du mouvement : %1.</translation>
    </message>
</context>
<context>
    <name>exo::ui::ExerciseTableModel</name>
    <message>
        <location filename="../../ui/app/exercises/exercise_table_model.cpp" line="+47"/>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Shipped with ExoRehab, read-only: duplicate it to change it</source>
        <translation>Fourni avec ExoRehab, en lecture seule : dupliquez-le pour le modifier</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>stored</source>
        <translation>enregistré</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>preset</source>
        <translation>préréglage</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Exercise</source>
        <translation>Exercice</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ramp-in</source>
        <translation>Montée progressive</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
</context>
<context>
    <name>exo::ui::ExercisesPage</name>
    <message>
        <location filename="../../ui/app/exercises/exercises_page.cpp" line="+45"/>
        <source>Save exercise</source>
        <translation>Enregistrer l&apos;exercice</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exercise</source>
        <translation>Exercice</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Exercise library</source>
        <translation>Bibliothèque d&apos;exercices</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>New</source>
        <translation>Nouveau</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duplicate</source>
        <translation>Dupliquer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An editable copy of the selected exercise</source>
        <translation>Une copie modifiable de l&apos;exercice sélectionné</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Library</source>
        <translation>Bibliothèque</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Subject to check the exercise against</source>
        <translation>Sujet pour lequel vérifier l&apos;exercice</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Check</source>
        <translation>Vérification</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Subject</source>
        <translation>Sujet</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Could not read the library: %1</source>
        <translation>Impossible de lire la bibliothèque : %1</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>none (the device&apos;s range)</source>
        <translation>aucun (plage de l&apos;appareil)</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>The paper&apos;s protocol is a preset and cannot be changed: duplicate it to make your own version.</source>
        <translation>Le protocole de l&apos;article est un préréglage et ne peut pas être modifié : dupliquez-le pour créer votre propre version.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stored exercises stay as the sessions ran them: duplicate one to change it.</source>
        <translation>Les exercices enregistrés restent tels que les séances les ont utilisés : dupliquez-en un pour le modifier.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>A new exercise: not saved yet.</source>
        <translation>Un nouvel exercice : pas encore enregistré.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>new exercise</source>
        <translation>nouvel exercice</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 copy</source>
        <translation>copie de %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Fix what the check names first</source>
        <translation>Corrigez d&apos;abord ce que la vérification signale</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Not saved: the exercise does not fit. %1</source>
        <translation>Non enregistré : l&apos;exercice n&apos;est pas compatible. %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Saving…</source>
        <translation>Enregistrement…</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Not saved.</source>
        <translation>Non enregistré.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Saved “%1”.</source>
        <translation>« %1 » enregistré.</translation>
    </message>
</context>
<context>
    <name>exo::ui::FirstAdminDialog</name>
    <message>
        <location filename="../../ui/app/accounts/first_admin_dialog.cpp" line="+21"/>
        <source>ExoRehab: first administrator</source>
        <translation>ExoRehab : premier administrateur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>This station has no account yet. Create the first administrator: they can then add the therapists&apos; accounts. Keep the password safe: nobody can read it back.</source>
        <translation>Ce poste n&apos;a encore aucun compte. Créez le premier administrateur : il pourra ensuite ajouter les comptes des thérapeutes. Gardez le mot de passe en lieu sûr : personne ne peut le relire.</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+17"/>
        <source>User name</source>
        <translation>Nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>e.g. amartin</source>
        <translation>p. ex. amartin</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+16"/>
        <source>Display name</source>
        <translation>Nom affiché</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>e.g. Anna Martin</source>
        <translation>p. ex. Anna Martin</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+15"/>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>at least %1 characters</source>
        <translation>au moins %1 caractères</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+13"/>
        <source>Password again</source>
        <translation>Mot de passe (confirmation)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Create the administrator</source>
        <translation>Créer l&apos;administrateur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quit</source>
        <translation>Quitter</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Type a user name.</source>
        <translation>Saisissez un nom d&apos;utilisateur.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Type the name to show, e.g. Anna Martin.</source>
        <translation>Saisissez le nom à afficher, p. ex. Anna Martin.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Type a password.</source>
        <translation>Saisissez un mot de passe.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The two passwords are not the same.</source>
        <translation>Les deux mots de passe ne sont pas identiques.</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>The account was not created: %1</source>
        <translation>Le compte n&apos;a pas été créé : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::HistoryPage</name>
    <message>
        <location filename="../../ui/app/history/history_page.cpp" line="+47"/>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Show the sessions of</source>
        <translation>Afficher les séances de</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject:</source>
        <translation>Sujet :</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stored sessions</source>
        <translation>Séances enregistrées</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Open</source>
        <translation>Ouvrir</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export CSV...</source>
        <translation>Exporter en CSV...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No session open: select one and press Open.</source>
        <translation>Aucune séance ouverte : sélectionnez-en une et appuyez sur Ouvrir.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>History status</source>
        <translation>État de l&apos;historique</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>Could not read the sessions: %1</source>
        <translation>Impossible de lire les séances : %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>All subjects</source>
        <translation>Tous les sujets</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>Session %1 · %2 · %3 · %4 on %5</source>
        <translation>Séance %1 · %2 · %3 · %4 sur %5</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Loading session %1…</source>
        <translation>Chargement de la séance %1…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The log of session %1 cannot be read: %2</source>
        <translation>Le journal de la séance %1 ne peut pas être lu : %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Session %1 has no stored samples to plot.</source>
        <translation>La séance %1 n&apos;a aucun échantillon enregistré à tracer.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Session %1: %2, plotted over the whole session.</source>
        <translation>Séance %1 : %2, tracé sur toute la séance.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Export the session&apos;s log as CSV</source>
        <translation>Exporter le journal de la séance en CSV</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exporting session %1 to %2…</source>
        <translation>Export de la séance %1 vers %2…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Session %1: %2 rows written to %3.</source>
        <translation>Séance %1 : %2 lignes écrites dans %3.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The CSV export of session %1 failed: %2</source>
        <translation>L&apos;export CSV de la séance %1 a échoué : %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::HistoryPlots</name>
    <message>
        <location filename="../../ui/app/history/history_plots.cpp" line="+11"/>
        <source>Plots of the open session</source>
        <translation>Courbes de la séance ouverte</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Plots of the open session over the whole session</source>
        <translation>Courbes de la séance ouverte sur toute sa durée</translation>
    </message>
</context>
<context>
    <name>exo::ui::HistoryReportActions</name>
    <message>
        <location filename="../../ui/app/history/history_report_actions.cpp" line="+33"/>
        <source>Session report (PDF)…</source>
        <translation>Rapport de séance (PDF)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A PDF of the open session: metrics, plots and events</source>
        <translation>Un PDF de la séance ouverte : mesures, courbes et événements</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Progress report (PDF)…</source>
        <translation>Rapport d&apos;évolution (PDF)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A PDF of the subject&apos;s sessions with trends, warm-started sessions marked</source>
        <translation>Un PDF des séances du sujet avec leurs tendances, les séances avec reprise des paramètres étant signalées</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Save the session&apos;s report as PDF</source>
        <translation>Enregistrer le rapport de la séance en PDF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the subject&apos;s progress report as PDF</source>
        <translation>Enregistrer le rapport d&apos;évolution du sujet en PDF</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PDF files (*.pdf)</source>
        <translation>Fichiers PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Writing the report of session %1 to %2…</source>
        <translation>Écriture du rapport de la séance %1 dans %2…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Report of session %1 (%2 pages) written to %3.</source>
        <translation>Rapport de la séance %1 (%2 pages) écrit dans %3.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The report of session %1 failed: %2</source>
        <translation>Le rapport de la séance %1 a échoué : %2</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Writing the progress report of %1 to %2…</source>
        <translation>Écriture du rapport d&apos;évolution de %1 dans %2…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Progress report of %1 (%2 pages) written to %3.</source>
        <translation>Rapport d&apos;évolution de %1 (%2 pages) écrit dans %3.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The progress report of %1 failed: %2</source>
        <translation>Le rapport d&apos;évolution de %1 a échoué : %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::HistoryTableModel</name>
    <message>
        <location filename="../../ui/app/history/history_table_model.cpp" line="+74"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N m</source>
        <translation>N m</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>No figure after 10 s: the exercise was not longer than 10 s.</source>
        <translation>Pas de valeur après 10 s : l&apos;exercice n&apos;a pas duré plus de 10 s.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Started</source>
        <translation>Début</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Subject</source>
        <translation>Sujet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercise</source>
        <translation>Exercice</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Backend</source>
        <translation>Matériel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>End reason</source>
        <translation>Raison de fin</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shoulder RMS error
(after 10 s)</source>
        <translation>Erreur RMS épaule
(après 10 s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Elbow RMS error
(after 10 s)</source>
        <translation>Erreur RMS coude
(après 10 s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shoulder
peak |u|</source>
        <translation>Épaule
|u| max</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Elbow
peak |u|</source>
        <translation>Coude
|u| max</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Note</source>
        <translation>Note</translation>
    </message>
</context>
<context>
    <name>exo::ui::ImpedanceReport</name>
    <message>
        <location filename="../../ui/report/impedance_report_pages.cpp" line="+28"/>
        <source>Figure</source>
        <translation>Grandeur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Baseline (first assessment day)</source>
        <translation>Référence (premier jour d&apos;évaluation)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SEM</source>
        <translation>ETM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MDC95</source>
        <translation>CMD95</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From</source>
        <translation>Calculé sur</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>days with repeats: %1; their assessments: %2</source>
        <translation>jours avec répétitions : %1 ; leurs évaluations : %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none yet: needs two assessments on one day</source>
        <translation>pas encore : il faut deux évaluations le même jour</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1: no fitted torque to plot.</source>
        <translation>%1 : aucun couple ajusté à tracer.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the arm&apos;s torque, measured and fitted</source>
        <translation>%1 : couple du bras, mesuré et ajusté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>torque</source>
        <translation>couple</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N m</source>
        <translation>N m</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>measured (drives less the exoskeleton&apos;s model)</source>
        <translation>mesuré (variateurs moins le modèle de l&apos;exosquelette)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fitted model</source>
        <translation>modèle ajusté</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Joint impedance over the sessions (● assessment, ○ ordinary session; whiskers: 95 % intervals; band: MDC)</source>
        <translation>Impédance articulaire au fil des séances (● évaluation, ○ séance ordinaire ; moustaches : intervalles à 95 % ; bande : CMD)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Minimal detectable change (MDC95 = 1.96·√2·SEM; SEM: the within-day standard deviation of repeated assessments)</source>
        <translation>Changement minimal détectable (CMD95 = 1,96·√2·ETM ; ETM : écart-type intra-journalier des évaluations répétées)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Passive stretch assessment: the arm&apos;s joint impedance</source>
        <translation>Évaluation par étirement passif : impédance articulaire du bras</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No estimate could be made from this session&apos;s log: %1</source>
        <translation>Aucune estimation n&apos;a pu être faite à partir de l&apos;enregistrement de cette séance : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::ImpedanceResultCard</name>
    <message>
        <location filename="../../ui/app/impedance/impedance_result_card.cpp" line="+27"/>
        <source>Assessment result</source>
        <translation>Résultat de l&apos;évaluation</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Passive stretch assessment #%1: the arm&apos;s joint impedance</source>
        <translation>Évaluation par étirement passif n° %1 : impédance articulaire du bras</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No estimate: %1</source>
        <translation>Pas d&apos;estimation : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::ImpedanceText</name>
    <message>
        <location filename="../../ui/report/impedance_text.cpp" line="+42"/>
        <source>%1 [%2, %3] %4</source>
        <translation>%1 [%2 ; %3] %4</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>the shoulder</source>
        <translation>l&apos;épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the elbow</source>
        <translation>le coude</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 stiffness K</source>
        <translation>%1 : raideur K</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 damping B</source>
        <translation>%1 : amortissement B</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 reflex gain R</source>
        <translation>%1 : gain réflexe R</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+10"/>
        <source>N·m/rad</source>
        <translation>N·m/rad</translation>
    </message>
    <message>
        <location line="-10"/>
        <location line="+11"/>
        <location line="+3"/>
        <source>N·m·s/rad</source>
        <translation>N·m·s/rad</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Stiffness K</source>
        <translation>Raideur K</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N·m/°</source>
        <translation>N·m/°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Damping B</source>
        <translation>Amortissement B</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+3"/>
        <source>N·m·s/°</source>
        <translation>N·m·s/°</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Rest angle q0</source>
        <translation>Angle de repos q0</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <location line="-13"/>
        <location line="+13"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-84"/>
        <source>%1 %2 (no interval: noiseless data)</source>
        <translation>%1 %2 (pas d&apos;intervalle : données sans bruit)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 %2 (interval narrower than the digits shown)</source>
        <translation>%1 %2 (intervalle plus étroit que les chiffres affichés)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1, not reliable</source>
        <comment>an interval wider than the figure</comment>
        <translation>%1, peu fiable</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>edge of the allowed range</source>
        <translation>bord de l&apos;amplitude permise</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>end-feel</source>
        <translation>sensation de fin de course</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>drive near its limit</source>
        <translation>variateur près de sa limite</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 range at end-feel</source>
        <translation>amplitude %1 à la sensation de fin de course</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>ROM</source>
        <comment>passive range of motion</comment>
        <translation>Amplitude</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Reflex gain R</source>
        <translation>Gain réflexe R</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reflex threshold v_th</source>
        <translation>Seuil réflexe v_th</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Range at %1 N m: %2° (%3) to %4° (%5), %6°</source>
        <translation>Amplitude à %1 N m : de %2° (%3) à %4° (%5), %6°</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>R² %1 · %2 samples</source>
        <translation>R² %1 · %2 échantillons</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · catch angle %1°</source>
        <translation> · angle du ressaut %1°</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · one speed band only (an ordinary session): wider intervals</source>
        <translation> · une seule plage de vitesse (séance ordinaire) : intervalles plus larges</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>no samples of %1 while the session ran</source>
        <translation>aucun échantillon pendant la séance pour %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>too slow: %1 never moved faster than %2 rad/s (a fit needs more than %3 rad/s)</source>
        <translation>trop lent : %1 n&apos;a jamais dépassé %2 rad/s (un ajustement demande plus de %3 rad/s)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>too short: %1 moved for %2 s (a fit needs at least %3 s of motion)</source>
        <translation>trop court : %1 n&apos;a bougé que %2 s (un ajustement demande au moins %3 s de mouvement)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>too small a range: %1 moved through %2 rad (a fit needs at least %3 rad)</source>
        <translation>amplitude trop faible : %1 n&apos;a parcouru que %2 rad (un ajustement demande au moins %3 rad)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the fit gave no result</source>
        <translation>l&apos;ajustement n&apos;a donné aucun résultat</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the estimate failed (its log could not be read or fitted)</source>
        <translation>l&apos;estimation a échoué (son enregistrement n&apos;a pu être lu ou ajusté)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>too stiff to stretch far enough: %1 reached %2° of range, where it resisted with %3 N m (a fit needs at least %4°)</source>
        <translation>trop raide pour un étirement suffisant : %1 a atteint %2° d&apos;amplitude, où il résistait avec %3 N m (un ajustement demande au moins %4°)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not be fitted: %1</source>
        <translation>Ajustement impossible : %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>the database file was removed or replaced while the session ran</source>
        <translation>le fichier de la base de données a été supprimé ou remplacé pendant la séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>only completed sessions are fitted</source>
        <translation>seules les séances terminées sont ajustées</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the estimate could not be stored in the database</source>
        <translation>l&apos;estimation n&apos;a pu être enregistrée dans la base de données</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Figure (95 % interval)</source>
        <translation>Grandeur (intervalle à 95 %)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SI units</source>
        <translation>Unités SI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clinical units</source>
        <translation>Unités cliniques</translation>
    </message>
</context>
<context>
    <name>exo::ui::ImpedanceTrendPanel</name>
    <message>
        <location filename="../../ui/app/impedance/impedance_trend_panel.cpp" line="+38"/>
        <source>Joint impedance over the sessions</source>
        <translation>Impédance articulaire au fil des séances</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Select a subject to see their joint impedance.</source>
        <translation>Sélectionnez un sujet pour voir son impédance articulaire.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reading the joint impedance…</source>
        <translation>Lecture de l&apos;impédance articulaire…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Could not read the joint impedance: %1</source>
        <translation>Impossible de lire l&apos;impédance articulaire : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::ImpedanceTrendPlot</name>
    <message>
        <location filename="../../ui/report/impedance_trend_plot.cpp" line="+53"/>
        <source>fitted value</source>
        <translation>valeur ajustée</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>grey: not reliable (interval wider than the figure)</source>
        <translation>en gris : peu fiable (intervalle plus large que la valeur)</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>MDC ± %1</source>
        <translation>CMD ± %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>No joint impedance measured yet: run a passive stretch assessment on the Session page.</source>
        <translation>Aucune impédance articulaire mesurée pour l&apos;instant : lancez une évaluation par étirement passif sur la page Séance.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Assessments: %1 (filled points). Ordinary sessions: %2 (hollow points; one speed band: wider intervals). </source>
        <translation>Évaluations : %1 (points pleins). Séances ordinaires : %2 (points creux ; une seule plage de vitesse : intervalles plus larges). </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Band: the first assessment day&apos;s mean ± the minimal detectable change (MDC95 = 1.96·√2·SEM, SEM from assessments repeated on one day); a point outside it has really changed.</source>
        <translation>Bande : moyenne du premier jour d&apos;évaluation ± le changement minimal détectable (CMD95 = 1,96·√2·ETM, ETM tirée des évaluations répétées un même jour) ; un point hors de la bande a réellement changé.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No minimal detectable change yet: it needs two assessments on the same day.</source>
        <translation>Pas encore de changement minimal détectable : il faut deux évaluations le même jour.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: sessions not fitted: %2 of %3, not drawn; the latest: %4.</source>
        <translation>%1 : séances non ajustées : %2 sur %3, non tracées ; la dernière : %4.</translation>
    </message>
</context>
<context>
    <name>exo::ui::JointSinusoidEditor</name>
    <message>
        <location filename="../../ui/app/exercises/joint_sinusoid_editor.cpp" line="+21"/>
        <source>Centre A</source>
        <translation>Centre A</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 centre A in degrees</source>
        <translation>%1, centre A en degrés</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+3"/>
        <location line="+13"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>The angle the motion swings around</source>
        <translation>L&apos;angle autour duquel le mouvement oscille</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude B</source>
        <translation>Amplitude B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 amplitude B in degrees</source>
        <translation>%1, amplitude B en degrés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far the motion goes each side of the centre</source>
        <translation>Jusqu&apos;où le mouvement va de chaque côté du centre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frequency ω</source>
        <translation>Fréquence ω</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 frequency omega in radians per second</source>
        <translation>%1, fréquence oméga en radians par seconde</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>2π rad/s is one cycle a second</source>
        <translation>2π rad/s correspond à un cycle par seconde</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Phase φ</source>
        <translation>Phase φ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 phase phi in degrees</source>
        <translation>%1, phase phi en degrés</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where in its cycle the motion starts</source>
        <translation>Où, dans son cycle, le mouvement commence</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>no motion (ω is 0)</source>
        <translation>aucun mouvement (ω vaut 0)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>one cycle every %1 s (%2 a minute)</source>
        <translation>un cycle toutes les %1 s (%2 par minute)</translation>
    </message>
</context>
<context>
    <name>exo::ui::LockScreen</name>
    <message>
        <location filename="../../ui/app/accounts/lock_screen.cpp" line="+32"/>
        <source>Locked screen</source>
        <translation>Écran verrouillé</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>ExoRehab is locked</source>
        <translation>ExoRehab est verrouillé</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session state</source>
        <translation>État de la séance</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+22"/>
        <source>Unlock</source>
        <translation>Déverrouiller</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Log in</source>
        <translation>Se connecter</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Session: %1   %2</source>
        <translation>Séance : %1   %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No session is running.</source>
        <translation>Aucune séance en cours.</translation>
    </message>
</context>
<context>
    <name>exo::ui::LoginDialog</name>
    <message>
        <location filename="../../ui/app/accounts/login_dialog.cpp" line="+17"/>
        <source>ExoRehab: log in</source>
        <translation>ExoRehab : connexion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Log in to ExoRehab</source>
        <translation>Connexion à ExoRehab</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Log in</source>
        <translation>Se connecter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quit</source>
        <translation>Quitter</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The login could not be checked: %1</source>
        <translation>La connexion n&apos;a pas pu être vérifiée : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::LoginForm</name>
    <message>
        <location filename="../../ui/app/accounts/login_form.cpp" line="+16"/>
        <location line="+8"/>
        <source>User name</source>
        <translation>Nom d&apos;utilisateur</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+7"/>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Type your user name.</source>
        <translation>Saisissez votre nom d&apos;utilisateur.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Type your password.</source>
        <translation>Saisissez votre mot de passe.</translation>
    </message>
</context>
<context>
    <name>exo::ui::MainWindow</name>
    <message>
        <location filename="../../ui/app/window/main_window.cpp" line="+45"/>
        <source>ExoRehab</source>
        <translation>ExoRehab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current subject, exercise and backend</source>
        <translation>Sujet, exercice et matériel actuels</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Pages</source>
        <translation>Pages</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Subjects</source>
        <translation>Sujets</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exercises</source>
        <translation>Exercices</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>History</source>
        <translation>Historique</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Device</source>
        <translation>Appareil</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>The clinic server is back, but this window could not connect: %1</source>
        <translation>Le serveur de la clinique est revenu, mais cette fenêtre n&apos;a pas pu s&apos;y connecter : %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Could not %1: %2</source>
        <translation>Échec de « %1 » : %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Engineering view</source>
        <translation>Vue &amp;ingénieur</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The controller&apos;s internals in the plots (u_NN, u_SM, ||s||, ||W_hat||), for the engineer; the therapist&apos;s view shows the angles, the errors and the torques</source>
        <translation>Les grandeurs internes du contrôleur dans les courbes (u_NN, u_SM, ||s||, ||W_hat||), pour l&apos;ingénieur ; la vue du thérapeute montre les angles, les erreurs et les couples</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Subject: %1   ·   Exercise: %2   ·   Backend: %3</source>
        <translation>Sujet : %1   ·   Exercice : %2   ·   Matériel : %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>not chosen</source>
        <translation>non choisi</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>A session is running</source>
        <translation>Une séance est en cours</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A session is running. Stop it smoothly (the arm returns to rest) and close ExoRehab?</source>
        <translation>Une séance est en cours. L&apos;arrêter en douceur (le bras revient au repos) et fermer ExoRehab ?</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stop the session and close</source>
        <translation>Arrêter la séance et fermer</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Keep the session running</source>
        <translation>Poursuivre la séance</translation>
    </message>
</context>
<context>
    <name>exo::ui::PendingRescueImport</name>
    <message>
        <location filename="../../ui/app/window/pending_rescue_import.cpp" line="+46"/>
        <source>A session kept on this station could not go into the clinic server: %1</source>
        <translation>Une séance gardée sur ce poste n&apos;a pas pu être transférée au serveur de la clinique : %1</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n session(s) kept on this station while the clinic server was away went into it.</source>
        <translation>
            <numerusform>%n séance gardée sur ce poste pendant l&apos;absence du serveur de la clinique y a été transférée.</numerusform>
            <numerusform>%n séances gardées sur ce poste pendant l&apos;absence du serveur de la clinique y ont été transférées.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>exo::ui::PlotCanvas</name>
    <message>
        <location filename="../../ui/plot/plot_canvas.cpp" line="+296"/>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>No data</source>
        <translation>Aucune donnée</translation>
    </message>
</context>
<context>
    <name>exo::ui::PlotWidget</name>
    <message>
        <location filename="../../ui/plot/plot_widget.cpp" line="+17"/>
        <source>Plots</source>
        <translation>Courbes</translation>
    </message>
</context>
<context>
    <name>exo::ui::PresetText</name>
    <message>
        <location filename="../../ui/app/exercises/preset_text.cpp" line="+12"/>
        <source>The shoulder and the elbow together, slow and smooth: the study&apos;s protocol</source>
        <translation>L&apos;épaule et le coude ensemble, lents et réguliers : le protocole de l&apos;étude</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>From the study of the adaptive neural network controller: Jebri, Madani, Djouani and Benallegue 2020, section 5.2</source>
        <translation>D&apos;après l&apos;étude du contrôleur à réseau de neurones adaptatif : Jebri, Madani, Djouani et Benallegue 2020, section 5.2</translation>
    </message>
</context>
<context>
    <name>exo::ui::ProgressReport</name>
    <message>
        <location filename="../../ui/report/progress_report.cpp" line="+47"/>
        <source>zero</source>
        <translation>zéro</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>learned (set gone)</source>
        <translation>appris (jeu supprimé)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>session %1 (v%2)</source>
        <translation>séance %1 (v%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>learned v%1</source>
        <translation>appris v%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exercise</source>
        <translation>Exercice</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Started from</source>
        <translation>Paramètres de départ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error shoulder (°)</source>
        <translation>Erreur RMS épaule (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error elbow (°)</source>
        <translation>Erreur RMS coude (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time to sliding surface (s)</source>
        <translation>Temps pour atteindre la surface de glissement (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak torque shoulder (N m)</source>
        <translation>Couple maximal épaule (N m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak torque elbow (N m)</source>
        <translation>Couple maximal coude (N m)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>(no sessions stored)</source>
        <translation>(aucune séance enregistrée)</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+1"/>
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+1"/>
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>last ||s|| ≥ delta</source>
        <translation>dernier ||s|| ≥ delta</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>RMS tracking error after 10 s</source>
        <translation>Erreur de suivi RMS après 10 s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error</source>
        <translation>erreur</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time to the sliding surface</source>
        <translation>Temps pour atteindre la surface de glissement</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>time</source>
        <translation>temps</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Peak torque</source>
        <translation>Couple maximal</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>|u|</source>
        <translation>|u|</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N m</source>
        <translation>N m</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ExoRehab progress report</source>
        <translation>Rapport d&apos;évolution ExoRehab</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Progress of subject %1</source>
        <translation>Évolution du sujet %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, born %2, %3 kg, %4 m. %5 sessions, %6 of them started from learned weights (tinted rows, filled points).</source>
        <translation>%1, né(e) en %2, %3 kg, %4 m. %5 séances, dont %6 démarrées à partir de paramètres appris (lignes teintées, points pleins).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Trends over the sessions (● from learned weights, ○ from zero, × did not complete)</source>
        <translation>Tendances au fil des séances (● à partir de paramètres appris, ○ à partir de zéro, × non terminée)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Sessions (oldest first; tinted: started from learned weights)</source>
        <translation>Séances (les plus anciennes d&apos;abord ; teintées : démarrées à partir de paramètres appris)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>RMS error: after the first 10 s (the transient), — for shorter sessions. Time to the sliding surface: the last time ||s|| ≥ delta, 0 when it never was. Peak torque: the largest |u| applied.</source>
        <translation>Erreur RMS : après les 10 premières secondes (le transitoire), — pour les séances plus courtes. Temps pour atteindre la surface de glissement : le dernier instant où ||s|| ≥ delta, 0 si cela ne s&apos;est jamais produit. Couple maximal : le plus grand |u| appliqué.</translation>
    </message>
</context>
<context>
    <name>exo::ui::ReportDocument</name>
    <message>
        <location filename="../../ui/report/report_document.cpp" line="+108"/>
        <source>Subject %1</source>
        <translation>Sujet %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ExoRehab · made %1 · %2</source>
        <translation>ExoRehab · généré le %1 · %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Page %1 of %2</source>
        <translation>Page %1 sur %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::ServerNotice</name>
    <message>
        <location filename="../../ui/app/session/server_notice.cpp" line="+8"/>
        <source>The clinic server is unreachable. A session goes on: its record is kept on this station and goes into the server by itself when the server is back.</source>
        <translation>Le serveur de la clinique est injoignable. Une séance continue : son enregistrement est gardé sur ce poste et transféré au serveur de lui-même dès son retour.</translation>
    </message>
</context>
<context>
    <name>exo::ui::ServerStatus</name>
    <message>
        <location filename="../../ui/app/window/server_status.cpp" line="+14"/>
        <source>Clinic server: connecting...</source>
        <translation>Serveur de la clinique : connexion en cours...</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Clinic server: connected</source>
        <translation>Serveur de la clinique : connecté</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Changes made on other stations appear here within a second.</source>
        <translation>Les modifications faites sur les autres postes apparaissent ici en moins d&apos;une seconde.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Clinic server unreachable: trying again</source>
        <translation>Serveur de la clinique injoignable : nouvel essai en cours</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A session running now goes on: its record is kept on this station and goes into the server by itself when the server is back.</source>
        <translation>Une séance en cours continue : son enregistrement est gardé sur ce poste et transféré au serveur de lui-même dès son retour.</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionBanner</name>
    <message>
        <location filename="../../ui/app/session/session_banner.cpp" line="+22"/>
        <source>Running session</source>
        <translation>Séance en cours</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Show the session</source>
        <translation>Afficher la séance</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Session: %1 · %2</source>
        <translation>Séance : %1 · %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionControls</name>
    <message>
        <location filename="../../ui/app/session/session_controls.cpp" line="+51"/>
        <source>Session choices and controls</source>
        <translation>Choix et commandes de la séance</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+29"/>
        <source>Subject</source>
        <translation>Sujet</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+7"/>
        <location filename="../../ui/app/session/session_controls.cpp" line="-28"/>
        <location line="+29"/>
        <source>Exercise</source>
        <translation>Exercice</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../ui/app/session/session_controls.cpp" line="-28"/>
        <location line="+29"/>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../../ui/app/session/session_controls.cpp" line="-20"/>
        <location line="+21"/>
        <source>Backend</source>
        <translation>Matériel</translation>
    </message>
    <message>
        <location filename="../../ui/app/session/session_controls.cpp" line="-18"/>
        <location line="+2"/>
        <location line="+99"/>
        <source>Start from this subject&apos;s learned weights</source>
        <translation>Partir des paramètres appris de ce sujet</translation>
    </message>
    <message>
        <location line="-97"/>
        <source>Which learned weights</source>
        <translation>Quels paramètres appris</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Start</source>
        <translation>Démarrer</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+167"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location line="-166"/>
        <source>Stop (return to rest)</source>
        <translation>Arrêter (retour au repos)</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Simulator</source>
        <translation>Simulateur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Emulated CAN</source>
        <translation>CAN émulé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SocketCAN can0</source>
        <translation>SocketCAN can0</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>SocketCAN can0 (this computer has no SocketCAN interface can0)</source>
        <translation>SocketCAN can0 (cet ordinateur n&apos;a pas d&apos;interface SocketCAN can0)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>this computer has no SocketCAN interface can0</source>
        <translation>cet ordinateur n&apos;a pas d&apos;interface SocketCAN can0</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>v%1 of session #%2 (%3)</source>
        <translation>v%1 de la séance n° %2 (%3)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>v%1 of session #%2 (%3, did not complete)</source>
        <translation>v%1 de la séance n° %2 (%3, inachevée)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Start from learned weights v%1 of session #%2</source>
        <translation>Partir des paramètres appris v%1 de la séance n° %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The assessment runs its own fixed-gain controller: it starts from no learned weights and saves none.</source>
        <translation>L&apos;évaluation utilise son propre contrôleur à gains fixes : elle ne part d&apos;aucun paramètre appris et n&apos;en enregistre aucun.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no learned weights for this controller yet</source>
        <translation>pas encore de paramètres appris pour ce contrôleur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Starts from scratch.</source>
        <translation>Part de zéro.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Learned in session #%1 on %2.</source>
        <translation>Appris lors de la séance n° %1 le %2.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Session #%1 did not complete: its weights may have adapted to a fault. Use them only on purpose.</source>
        <translation>La séance n° %1 ne s&apos;est pas terminée : ses paramètres ont pu s&apos;adapter à un défaut. Ne les utilisez qu&apos;à dessein.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>v%1 of session #%2</source>
        <translation>v%1 de la séance n° %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>v%1 of session #%2 (did not complete)</source>
        <translation>v%1 de la séance n° %2 (inachevée)</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>locked while a session runs</source>
        <translation>verrouillé pendant une séance</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the assessment runs its own fixed-gain controller</source>
        <translation>l&apos;évaluation utilise son propre contrôleur à gains fixes</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The choices are locked while a session runs.</source>
        <translation>Les choix sont verrouillés pendant une séance.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionPage</name>
    <message>
        <location filename="../../ui/app/session/session_page.cpp" line="+50"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location filename="../../ui/app/session/estop_button.cpp" line="+13"/>
        <source>EMERGENCY STOP
(Esc or F12)</source>
        <translation>ARRÊT D&apos;URGENCE
(Échap ou F12)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Emergency stop</source>
        <translation>Arrêt d&apos;urgence</translation>
    </message>
    <message>
        <location filename="../../ui/app/session/session_page.cpp" line="+19"/>
        <source>Safety and session events</source>
        <translation>Événements de sécurité et de séance</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Events</source>
        <translation>Événements</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>The clinic server is unreachable: the subjects and exercises are read again when it is back.</source>
        <translation>Le serveur de la clinique est injoignable : les sujets et les exercices seront relus à son retour.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The subjects and exercises cannot be read now: %1</source>
        <translation>Les sujets et les exercices ne peuvent pas être lus pour l&apos;instant : %1</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Add a subject on the Subjects page first.</source>
        <translation>Ajoutez d&apos;abord un sujet sur la page Sujets.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Add an exercise on the Exercises page first.</source>
        <translation>Ajoutez d&apos;abord un exercice sur la page Exercices.</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>The emulated CAN bench has not been homed since ExoRehab started: home it on the Device page, with no patient attached, then start the session.</source>
        <translation>Le banc CAN émulé n&apos;a pas été référencé depuis le démarrage d&apos;ExoRehab : référencez-le sur la page Appareil, sans patient installé, puis démarrez la séance.</translation>
    </message>
    <message>
        <location line="+131"/>
        <source>v%1 of session #%2</source>
        <translation>v%1 de la séance n° %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>v%1 of session #%2 (did not complete)</source>
        <translation>v%1 de la séance n° %2 (inachevée)</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>drives: simulator</source>
        <translation>variateurs : simulateur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>drives: enabling</source>
        <translation>variateurs : activation</translation>
    </message>
    <message>
        <location line="+75"/>
        <source>could not start</source>
        <translation>n&apos;a pas pu démarrer</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Saving the note…</source>
        <translation>Enregistrement de la note…</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Note saved with session #%1.</source>
        <translation>Note enregistrée avec la séance n° %1.</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>The note was not saved: %1</source>
        <translation>La note n&apos;a pas été enregistrée : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionPlots</name>
    <message>
        <location filename="../../ui/app/session/session_plots.cpp" line="+15"/>
        <source>Live plots</source>
        <translation>Courbes en direct</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Show the whole session (else the last 10 s)</source>
        <translation>Toute la séance (sinon les 10 dernières s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the whole session</source>
        <translation>Toute la séance</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Live plots of the session</source>
        <translation>Courbes en direct de la séance</translation>
    </message>
    <message>
        <location filename="../../ui/report/session_plot_set.cpp" line="+77"/>
        <source>%1: stopped</source>
        <comment>a plot&apos;s title once the controller stopped</comment>
        <translation>%1 : arrêté</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>angle</source>
        <translation>angle</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Shoulder angle</source>
        <translation>Angle de l&apos;épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow angle</source>
        <translation>Angle du coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>desired</source>
        <translation>consigne</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>target</source>
        <translation>cible</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>measured</source>
        <translation>mesure</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shoulder tracking error</source>
        <translation>Erreur de suivi de l&apos;épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow tracking error</source>
        <translation>Erreur de suivi du coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>q_des − q</source>
        <translation>q_des − q</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>target − measured</source>
        <translation>cible − mesuré</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shoulder torque</source>
        <translation>Couple de l&apos;épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow torque</source>
        <translation>Couple du coude</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Sliding variable ||s||</source>
        <translation>Variable de glissement ||s||</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>delta = %1</source>
        <translation>delta = %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Network weights ||W_hat||</source>
        <translation>Paramètres du réseau ||W_hat||</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>error</source>
        <translation>erreur</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+2"/>
        <source>torque</source>
        <translation>couple</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>N m</source>
        <translation>N m</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>u_NN</source>
        <translation>u_NN</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>u_SM</source>
        <translation>u_SM</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+2"/>
        <source>||s||</source>
        <translation>||s||</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+2"/>
        <source>||W_hat||</source>
        <translation>||W_hat||</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionReadout</name>
    <message>
        <location filename="../../ui/app/session/session_readout.cpp" line="+13"/>
        <source>Angles and torques now</source>
        <translation>Angles et couples actuels</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Shoulder  –      Elbow  –</source>
        <translation>Épaule  –      Coude  –</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1  %2° (target %3°)   %4 N m</source>
        <translation>%1  %2° (consigne %3°)   %4 N m</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionReport</name>
    <message>
        <location filename="../../ui/report/session_report.cpp" line="+36"/>
        <source>No samples were recorded: nothing to plot.</source>
        <translation>Aucun échantillon n&apos;a été enregistré : rien à tracer.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The log cannot be read: %1</source>
        <translation>Le journal ne peut pas être lu : %1</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>ExoRehab session report</source>
        <translation>Rapport de séance ExoRehab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Session %1 · %2 · %3</source>
        <translation>Séance %1 · %2 · %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Subject</source>
        <translation>Sujet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Session</source>
        <translation>Séance</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tracking, per joint (over the exercise; the transient is the first 10 s)</source>
        <translation>Suivi, par articulation (sur l&apos;exercice ; le transitoire correspond aux 10 premières secondes)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Appendix: the controller and its loop (for the engineer)</source>
        <translation>Annexe : le contrôleur et sa boucle (pour l&apos;ingénieur)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sliding surface and adaptation</source>
        <translation>Surface de glissement et adaptation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercise parameters (SI units: rad, s, rad/s)</source>
        <translation>Paramètres de l&apos;exercice (unités SI : rad, s, rad/s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source>(not stored)</source>
        <translation>(non enregistrés)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Controller gains: %1</source>
        <translation>Gains du contrôleur : %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Timing of the control loop</source>
        <translation>Mesures temporelles de la boucle de commande</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The audit trail when this report was made</source>
        <translation>Le journal d&apos;audit au moment de ce rapport</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>Plots over the whole session: angles and tracking errors (degrees)</source>
        <translation>Courbes sur toute la séance : angles et erreurs de suivi (degrés)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plots over the whole session: torques (N m), the sliding variable and the network weights</source>
        <translation>Courbes sur toute la séance : couples (N m), variable de glissement et paramètres du réseau</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Events (%1)</source>
        <translation>Événements (%1)</translation>
    </message>
    <message>
        <location filename="../../ui/report/session_report_tables.cpp" line="+71"/>
        <source>real-time scheduling in effect (priority %1)</source>
        <translation>ordonnancement temps réel actif (priorité %1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>real-time scheduling NOT in effect: the loop ran with normal scheduling</source>
        <translation>ordonnancement temps réel NON actif : la boucle a tourné en ordonnancement normal</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>INTERRUPTED: the program ended before the session did (a crash, a kill or a power cut). </source>
        <translation>INTERROMPUE (PLANTAGE) : le programme s&apos;est arrêté avant la fin de la séance (plantage, arrêt forcé ou coupure de courant). </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>ABORTED: the session was stopped before its end: %1. </source>
        <translation>INTERROMPUE (ARRÊT) : la séance a été arrêtée avant sa fin : %1. </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>STILL RUNNING: the session had not ended when this report was made. </source>
        <translation>TOUJOURS EN COURS : la séance n&apos;était pas terminée lorsque ce rapport a été établi. </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ENDED EARLY: a fault ended the exercise before its end. %1. </source>
        <translation>ARRÊTÉE TÔT : un défaut a mis fin à l&apos;exercice avant son terme. %1. </translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+14"/>
        <source>Code</source>
        <translation>Code</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Record</source>
        <translation>Fiche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not found in the file</source>
        <translation>introuvable dans le fichier</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>shoulder </source>
        <translation>épaule </translation>
    </message>
    <message>
        <location line="+0"/>
        <source>elbow </source>
        <translation>coude </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>device limits</source>
        <translation>limites de l&apos;appareil</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sex</source>
        <translation>Sexe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Age</source>
        <translation>Âge</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 years (born %2)</source>
        <translation>%1 ans (né(e) en %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dominant side</source>
        <translation>Côté dominant</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Body mass</source>
        <translation>Masse corporelle</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height</source>
        <translation>Taille</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Allowed range</source>
        <translation>Plage autorisée</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no: the learned weights started at zero</source>
        <translation>non : les paramètres appris sont partis de zéro</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>yes: learned weights version %1, learned in session %2</source>
        <translation>oui : paramètres appris version %1, appris lors de la séance %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>(unknown)</source>
        <translation>(inconnue)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Started</source>
        <translation>Début</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ended</source>
        <translation>Fin</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>— (no end stored)</source>
        <translation>— (aucune fin enregistrée)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location line="-79"/>
        <source>This report shows what was recorded: %1.</source>
        <translation>Ce rapport montre ce qui a été enregistré : %1.</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>left</source>
        <comment>the dominant side</comment>
        <translation>gauche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right</source>
        <comment>the dominant side</comment>
        <translation>droit</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>the loop&apos;s memory locked</source>
        <translation>mémoire de la boucle verrouillée</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the loop&apos;s memory NOT all locked</source>
        <translation>mémoire de la boucle PAS entièrement verrouillée</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>STOPPED: the therapist stopped the session before its planned end (exercise given: %1); the arm was returned to rest. </source>
        <translation>ARRÊTÉE : le thérapeute a arrêté la séance avant sa fin prévue (exercice donné : %1) ; le bras a été ramené au repos. </translation>
    </message>
    <message>
        <location line="+39"/>
        <source>%1° to %2°</source>
        <translation>de %1° à %2°</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>yes: learned weights no longer stored (record %1)</source>
        <translation>oui : paramètres appris qui ne sont plus conservés (enregistrement %1)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>exercise %1</source>
        <translation>exercice %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>exercise %1 s</source>
        <translation>exercice %1 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1; recorded: %2</source>
        <comment>the exercise, then the log&apos;s extent</comment>
        <translation>%1 ; enregistré : %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Run by</source>
        <translation>Menée par</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(before accounts)</source>
        <translation>(avant les comptes)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exercise</source>
        <translation>Exercice</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Backend</source>
        <translation>Matériel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, paced at the control rate</source>
        <translation>, cadencé à la fréquence de commande</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, free-running (simulation)</source>
        <translation>, sans cadencement (simulation)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Real-time setup</source>
        <translation>Configuration temps réel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End reason</source>
        <translation>Raison de fin</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Learned weights</source>
        <translation>Paramètres appris</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Therapist note</source>
        <translation>Note du thérapeute</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(none)</source>
        <translation>(aucune)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Per joint</source>
        <translation>Par articulation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>RMS tracking error after 10 s (°)</source>
        <translation>Erreur de suivi RMS après 10 s (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max |tracking error| after 10 s (°)</source>
        <translation>|Erreur de suivi| max après 10 s (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS tracking error, whole exercise (°)</source>
        <translation>Erreur de suivi RMS, exercice entier (°)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max |tracking error|, whole exercise (°)</source>
        <translation>|Erreur de suivi| max, exercice entier (°)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Transient over (last |e| ≥ 0.57°) (s)</source>
        <translation>Fin du transitoire (dernier |e| ≥ 0,57°) (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Range of motion reached (°)</source>
        <translation>Amplitude articulaire atteinte (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS torque (N m)</source>
        <translation>Couple RMS (N m)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 to %2</source>
        <comment>a range reached</comment>
        <translation>de %1 à %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Peak |torque| (N m)</source>
        <translation>|Couple| max (N m)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Torque limit (N m)</source>
        <translation>Limite de couple (N m)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>* from the recorded log: the session did not end, no metrics were stored</source>
        <translation>* d&apos;après le journal enregistré : la séance ne s&apos;est pas terminée, aucune mesure n&apos;a été enregistrée</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 s (the last time ||s|| ≥ delta)</source>
        <translation>%1 s (dernier instant où ||s|| ≥ delta)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>from the start (||s|| never reached delta)</source>
        <translation>dès le début (||s|| n&apos;a jamais atteint delta)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 s * (the last time ||s|| ≥ delta in the recorded log)</source>
        <translation>%1 s * (dernier instant où ||s|| ≥ delta dans le journal enregistré)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>from the start * (||s|| never reached delta in the log)</source>
        <translation>dès le début * (||s|| n&apos;a jamais atteint delta dans le journal)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>never (||s|| never reached delta)</source>
        <translation>jamais (||s|| n&apos;a jamais atteint delta)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>for good from t = %1 s; adapting for %2 s in all</source>
        <translation>définitivement à partir de t = %1 s ; adaptation pendant %2 s au total</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not frozen at the end (||s|| ≥ delta on the last sample)</source>
        <translation>non figée à la fin (||s|| ≥ delta sur le dernier échantillon)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Time to the sliding surface</source>
        <translation>Temps pour atteindre la surface de glissement</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dead zone delta</source>
        <translation>Zone morte delta</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak ||s||</source>
        <translation>||s|| max</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1; after 10 s: %2</source>
        <translation>%1 ; après 10 s : %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Adaptation frozen (||s|| &lt; delta)</source>
        <translation>Adaptation figée (||s|| &lt; delta)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Final ||W_hat||</source>
        <translation>||W_hat|| final</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Share of the torque from u_NN</source>
        <translation>Part du couple due à u_NN</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>first second %1, after 10 s %2</source>
        <translation>première seconde %1, après 10 s %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Torque at its limit</source>
        <translation>Couple à sa limite</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 control steps</source>
        <translation>%1 pas de commande</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Control loop (µs)</source>
        <translation>Boucle de commande (µs)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mean</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>99th percentile</source>
        <translation>99e centile</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Period</source>
        <translation>Période</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wake-up latency</source>
        <translation>Latence de réveil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compute</source>
        <translation>Calcul</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cycles</source>
        <translation>Cycles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Overruns (deadline missed)</source>
        <translation>Dépassements (échéance manquée)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Telemetry samples dropped</source>
        <translation>Échantillons de télémétrie perdus</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Samples lost by the recorder</source>
        <translation>Échantillons perdus par l&apos;enregistreur</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Time</source>
        <translation>Temps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kind</source>
        <translation>Type</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint</source>
        <translation>Articulation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What happened</source>
        <translation>Ce qui s&apos;est passé</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(no events stored)</source>
        <translation>(aucun événement enregistré)</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionStateBar</name>
    <message>
        <location filename="../../ui/app/session/session_state_bar.cpp" line="+50"/>
        <source>MOVING TO THE START POSITION</source>
        <translation>MISE EN POSITION DE DÉPART</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ENDED EARLY (fault), back at rest</source>
        <translation>ARRÊTÉE TÔT (défaut), bras au repos</translation>
    </message>
    <message>
        <location line="-18"/>
        <location line="+21"/>
        <source>IDLE</source>
        <translation>EN ATTENTE</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>PREPARING</source>
        <translation>PRÉPARATION</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RUNNING</source>
        <translation>EN COURS</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PAUSING</source>
        <translation>MISE EN PAUSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PAUSED</source>
        <translation>EN PAUSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>STOPPING (returning to rest)</source>
        <translation>ARRÊT (retour au repos)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>COMPLETED</source>
        <translation>TERMINÉE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ABORTED</source>
        <translation>INTERROMPUE</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+2"/>
        <source>Session state</source>
        <translation>État de la séance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Elapsed and total time</source>
        <translation>Temps écoulé et total</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session number</source>
        <translation>Numéro de séance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warm start</source>
        <translation>Reprise des paramètres</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drive states</source>
        <translation>État des variateurs</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>STOPPED, back at rest</source>
        <translation>ARRÊTÉE, bras au repos</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: %2</source>
        <comment>the state, then why it ended</comment>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 / %2 (%3 left)</source>
        <translation>%1 / %2 (reste %3)</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+10"/>
        <source>return to rest %1</source>
        <translation>retour au repos %1</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>paused for %1</source>
        <translation>en pause depuis %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>to the start position %1</source>
        <translation>vers la position de départ %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Ready: about %1 s to the start position,</source>
        <translation>Prêt : environ %1 s pour rejoindre la position de départ,</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>then %1 of exercise</source>
        <translation>puis %1 d&apos;exercice</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>nothing to start yet</source>
        <translation>rien à lancer pour le moment</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>session #%1</source>
        <translation>séance n° %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>new session</source>
        <translation>nouvelle séance</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>warm start: no</source>
        <translation>reprise des paramètres : non</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>warm start: %1</source>
        <translation>reprise des paramètres : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionSummaryCard</name>
    <message>
        <location filename="../../ui/app/session/session_summary_card.cpp" line="+17"/>
        <source>Session summary</source>
        <translation>Résumé de la séance</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session result</source>
        <translation>Résultat de la séance</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Session metrics</source>
        <translation>Mesures de la séance</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Note on this session</source>
        <translation>Note sur cette séance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How did the session go? (saved with the session)</source>
        <translation>Comment s&apos;est passée la séance ? (enregistré avec la séance)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <source>Save note</source>
        <translation>Enregistrer la note</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Note saved</source>
        <translation>Note enregistrée</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>New session</source>
        <translation>Nouvelle séance</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Note</source>
        <translation>Note</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Session #%1 completed</source>
        <translation>Séance n° %1 terminée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Session #%1 stopped</source>
        <translation>Séance n° %1 arrêtée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Session #%1 ended early</source>
        <translation>Séance n° %1 arrêtée tôt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Session #%1 aborted</source>
        <translation>Séance n° %1 interrompue</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>End: %1</source>
        <translation>Fin : %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exercise given: %1</source>
        <translation>Exercice donné : %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>RMS error after the transient: shoulder %1°, elbow %2°</source>
        <translation>Erreur RMS après le transitoire : épaule %1°, coude %2°</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>RMS error after the transient: — (the exercise was 10 s or shorter)</source>
        <translation>Erreur RMS après le transitoire : — (l&apos;exercice a duré 10 s ou moins)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak torque: %1 N m</source>
        <translation>Couple maximal : %1 N m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Time to the sliding surface: %1 s</source>
        <translation>Temps pour atteindre la surface de glissement : %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time to the sliding surface: at once (||s|| stayed below delta)</source>
        <translation>Temps pour atteindre la surface de glissement : immédiat (||s|| resté sous delta)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warm start: learned weights version %1 from session #%2</source>
        <translation>Reprise : paramètres appris version %1 de la séance n° %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+6"/>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Warm start: no (started from scratch)</source>
        <translation>Reprise : non (départ de zéro)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>  (chosen on purpose: that session was %1, it did not complete)</source>
        <translation>  (choisis à dessein : cette séance a été %1, elle ne s&apos;est pas terminée)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The clinic server went away before the exercise began; the session went on, recorded on this station.</source>
        <translation>Le serveur de la clinique a été perdu avant le début de l&apos;exercice ; la séance a continué, enregistrée sur ce poste.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The clinic server went away %1 s into the session; the session went on, recorded on this station.</source>
        <translation>Le serveur de la clinique a été perdu à %1 s de séance ; la séance a continué, enregistrée sur ce poste.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The server was back %1 s in; this station held the subject again from then on.</source>
        <translation>Le serveur est revenu à %1 s ; ce poste a de nouveau réservé le sujet à partir de là.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The server was back %1 s in, but the subject could not be held again: %2</source>
        <translation>Le serveur est revenu à %1 s, mais le sujet n&apos;a pas pu être réservé de nouveau : %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Its whole record went into the server afterwards: nothing was lost.</source>
        <translation>Tout son enregistrement a ensuite été transféré au serveur : rien n&apos;a été perdu.</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+10"/>
        <source>Learned weights saved as version %1</source>
        <translation>Paramètres appris enregistrés en version %1</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Its record waits on this station and goes into the server by itself when the server is back (%1).</source>
        <translation>Son enregistrement attend sur ce poste et sera transféré au serveur de lui-même à son retour (%1).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Learned weights saved as version %1, offered next time as those of a stopped session</source>
        <translation>Paramètres appris enregistrés en version %1, proposés la prochaine fois comme ceux d&apos;une séance arrêtée</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Learned weights kept as version %1, not offered next time: the session did not complete</source>
        <translation>Paramètres appris conservés en version %1, non proposés la prochaine fois : la séance ne s&apos;est pas terminée</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Learned weights not saved: %1</source>
        <translation>Paramètres appris non enregistrés : %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The session ran but its record could not be closed in the database: %1</source>
        <translation>La séance a eu lieu mais son enregistrement n&apos;a pas pu être clos dans la base de données : %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Nothing of its end could be kept: ask the administrator to check the disk.</source>
        <translation>Rien de sa fin n&apos;a pu être conservé : demandez à l&apos;administrateur de vérifier le disque.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Its end, its log and the learned weights are kept in %1 (the administrator brings them back with: exorehab-cli db import-rescue).</source>
        <translation>Sa fin, son journal et les paramètres appris sont conservés dans %1 (l&apos;administrateur les récupère avec : exorehab-cli db import-rescue).</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The session could not start</source>
        <translation>La séance n&apos;a pas pu démarrer</translation>
    </message>
</context>
<context>
    <name>exo::ui::SessionText</name>
    <message>
        <location filename="../../ui/report/session_text.cpp" line="-17"/>
        <source>ended early</source>
        <translation>arrêtée tôt</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>completed</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>aborted</source>
        <translation>interrompue (arrêt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>interrupted</source>
        <translation>interrompue (plantage)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>stopped</source>
        <translation>arrêtée</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 samples over %2 s</source>
        <translation>%1 échantillons sur %2 s</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 of %2</source>
        <comment>exercise time delivered of planned, mm:ss</comment>
        <translation>%1 sur %2</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>d MMM yyyy</source>
        <extracomment>The date in a sentence, in QDate&apos;s format letters (MMM: the month&apos;s short name).</extracomment>
        <translation>d MMM yyyy</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1, %2</source>
        <extracomment>A date, then a time, in a sentence: &quot;17 Dec 2026, 11:28&quot;.</extracomment>
        <translation>%1, %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::SignInFlow</name>
    <message>
        <location filename="../../ui/app/accounts/sign_in_flow.cpp" line="+28"/>
        <source>ExoRehab cannot read its accounts</source>
        <translation>ExoRehab ne peut pas lire ses comptes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The accounts cannot be read: %1</source>
        <translation>Les comptes ne peuvent pas être lus : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::StationCheckText</name>
    <message>
        <location filename="../../ui/app/device/station_check_text.cpp" line="+13"/>
        <source>shoulder</source>
        <translation>épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>elbow</source>
        <translation>coude</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>ask the administrator to install the ExoRehab package (it adds the &apos;%1&apos; group and its real-time rule) and to add the user &apos;%2&apos; to that group; then log out of the computer and in again.</source>
        <translation>demandez à l&apos;administrateur d&apos;installer le paquet ExoRehab (il ajoute le groupe « %1 » et sa règle temps réel) et d&apos;ajouter l&apos;utilisateur « %2 » à ce groupe ; puis fermez la session de l&apos;ordinateur et rouvrez-la.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>ask the administrator to add the user &apos;%1&apos; to the &apos;%2&apos; group (sudo adduser %1 %2), then log out of the computer and in again.</source>
        <translation>demandez à l&apos;administrateur d&apos;ajouter l&apos;utilisateur « %1 » au groupe « %2 » (sudo adduser %1 %2), puis fermez la session de l&apos;ordinateur et rouvrez-la.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the user &apos;%1&apos; was added to the &apos;%2&apos; group after this login: log out of the computer and in again.</source>
        <translation>l&apos;utilisateur « %1 » a été ajouté au groupe « %2 » après l&apos;ouverture de cette session : fermez la session de l&apos;ordinateur et rouvrez-la.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the user &apos;%1&apos; is in the &apos;%2&apos; group but this login did not apply its limits: start ExoRehab from the desktop&apos;s own login.</source>
        <translation>l&apos;utilisateur « %1 » est dans le groupe « %2 » mais cette session n&apos;a pas appliqué ses limites : lancez ExoRehab depuis la connexion du bureau.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Real-time scheduling is in effect: the control loop runs ahead of the other programs on this computer.</source>
        <translation>L&apos;ordonnancement temps réel est actif : la boucle de commande passe avant les autres programmes de cet ordinateur.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Real-time scheduling is NOT in effect: other programs may hold the control loop up and end a session early. To fix it, %1</source>
        <translation>L&apos;ordonnancement temps réel n&apos;est PAS actif : d&apos;autres programmes peuvent retenir la boucle de commande et arrêter une séance avant son terme. Pour y remédier, %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>This computer held the control loop for %1 ms during the check, longer than the %2 ms after which a session ends its exercise early: a session may end early. Close other programs before the patient is strapped in.</source>
        <translation>Cet ordinateur a retenu la boucle de commande %1 ms pendant la vérification, plus que les %2 ms au-delà desquels une séance arrête son exercice : une séance peut s&apos;arrêter tôt. Fermez les autres programmes avant d&apos;installer le patient.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>This computer held the control loop for %1 ms during the check (a session notes a warning above %2 ms): sessions will run, with timing warnings.</source>
        <translation>Cet ordinateur a retenu la boucle de commande %1 ms pendant la vérification (une séance note un avertissement au-delà de %2 ms) : les séances se dérouleront, avec des avertissements de régularité.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Real-time scheduling is not in effect.</source>
        <translation>L&apos;ordonnancement temps réel n&apos;est pas actif.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The control loop&apos;s memory is not locked in RAM (this login&apos;s limit is too low): a page fault may hold the loop up.</source>
        <translation>La mémoire de la boucle de commande n&apos;est pas verrouillée en RAM (la limite de cette session est trop basse) : un défaut de page peut retenir la boucle.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The CAN interface %1 does not exist on this computer.</source>
        <translation>L&apos;interface CAN %1 n&apos;existe pas sur cet ordinateur.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The network interface %1 is not a CAN interface.</source>
        <translation>L&apos;interface réseau %1 n&apos;est pas une interface CAN.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The CAN interface %1 is down: bring it up at %2 bit/s.</source>
        <translation>L&apos;interface CAN %1 est désactivée : activez-la à %2 bit/s.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The CAN controller reports the state %1: check the cables and the terminations.</source>
        <translation>Le contrôleur CAN indique l&apos;état %1 : vérifiez les câbles et les terminaisons.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The CAN interface runs at %1 bit/s but the drives&apos; configuration says %2 bit/s.</source>
        <translation>L&apos;interface CAN fonctionne à %1 bit/s mais la configuration des variateurs indique %2 bit/s.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The CAN interface is in use by another ExoRehab program: the drives were not asked.</source>
        <translation>L&apos;interface CAN est utilisée par un autre programme ExoRehab : les variateurs n&apos;ont pas été interrogés.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The %1 drive did not answer.</source>
        <translation>Le variateur (%1) n&apos;a pas répondu.</translation>
    </message>
</context>
<context>
    <name>exo::ui::SubjectFieldCheck</name>
    <message>
        <location filename="../../ui/app/subjects/subject_field_check.cpp" line="+37"/>
        <source>Enter a code (1 to %1 characters)</source>
        <translation>Saisissez un code (1 à %1 caractères)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The code must have at most %1 characters</source>
        <translation>Le code doit avoir au plus %1 caractères</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Another subject already has this code: choose another</source>
        <translation>Un autre sujet a déjà ce code : choisissez-en un autre</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No subject has this code any more</source>
        <translation>Plus aucun sujet n&apos;a ce code</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use letters, digits, &apos;-&apos; and &apos;_&apos; only: a pseudonymous code, never a name</source>
        <translation>Utilisez uniquement des lettres, des chiffres, « - » et « _ » : un code pseudonyme, jamais un nom</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Choose F or M</source>
        <translation>Choisissez F ou H</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Birth year must be between %1 and %2</source>
        <translation>L&apos;année de naissance doit être comprise entre %1 et %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Body mass must be between %1 and %2 kg</source>
        <translation>La masse corporelle doit être comprise entre %1 et %2 kg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Height must be between %1 and %2 m</source>
        <translation>La taille doit être comprise entre %1 et %2 m</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose left or right</source>
        <translation>Choisissez gauche ou droite</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The minimum must be below the maximum</source>
        <translation>Le minimum doit être inférieur au maximum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The range must lie inside the device&apos;s range, %1 to %2</source>
        <translation>La plage doit être comprise dans celle de l&apos;appareil, de %1 à %2</translation>
    </message>
</context>
<context>
    <name>exo::ui::SubjectFormDialog</name>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+36"/>
        <source>Edit subject %1</source>
        <translation>Modifier le sujet %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>New subject</source>
        <translation>Nouveau sujet</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Subject code</source>
        <translation>Code du sujet</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>e.g. P-0042</source>
        <translation>p. ex. P-0042</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A pseudonymous code, never a name</source>
        <translation>Un code pseudonyme, jamais un nom</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="-41"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+1"/>
        <source>Code</source>
        <translation>Code</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+2"/>
        <location line="+5"/>
        <source>Sex</source>
        <translation>Sexe</translation>
    </message>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="-2"/>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>M</source>
        <translation>H</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+2"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+4"/>
        <location line="+1"/>
        <source>Birth year</source>
        <translation>Année de naissance</translation>
    </message>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="-1"/>
        <source>e.g. 1961</source>
        <translation>p. ex. 1961</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Body mass in kilograms</source>
        <translation>Masse corporelle en kilogrammes</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>e.g. 72.5</source>
        <translation>p. ex. 72,5</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+3"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+2"/>
        <source>Body mass</source>
        <translation>Masse corporelle</translation>
    </message>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+0"/>
        <source>kg</source>
        <translation>kg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Height in metres</source>
        <translation>Taille en mètres</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>e.g. 1.72</source>
        <translation>p. ex. 1,72</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+3"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+1"/>
        <source>Height</source>
        <translation>Taille</translation>
    </message>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+0"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+2"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+2"/>
        <location line="+4"/>
        <source>Dominant side</source>
        <translation>Côté dominant</translation>
    </message>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="-3"/>
        <source>not given</source>
        <translation>non précisé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <location filename="../../ui/app/audit/audit_change_text.cpp" line="+3"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+4"/>
        <source>Shoulder range</source>
        <translation>Plage de l&apos;épaule</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+1"/>
        <source>Elbow range</source>
        <translation>Plage du coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="+9"/>
        <location line="+3"/>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <location filename="../../ui/app/subjects/subject_form_dialog.cpp" line="-36"/>
        <source>choose…</source>
        <translation>à choisir…</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Clinical notes (no names)</source>
        <translation>Notes cliniques (sans nom)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+140"/>
        <source>Save changes</source>
        <translation>Enregistrer les modifications</translation>
    </message>
    <message>
        <location line="-140"/>
        <location line="+140"/>
        <source>Add subject</source>
        <translation>Ajouter le sujet</translation>
    </message>
    <message>
        <location line="-136"/>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Shoulder</source>
        <translation>Épaule</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Elbow</source>
        <translation>Coude</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 range minimum in degrees</source>
        <translation>%1, minimum de la plage en degrés</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 range maximum in degrees</source>
        <translation>%1, maximum de la plage en degrés</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>° to</source>
        <translation>° à</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>° (empty: the device&apos;s range)</source>
        <translation>° (vide : plage de l&apos;appareil)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Choose F or M</source>
        <translation>Choisissez F ou M</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Enter the year of birth, e.g. 1961</source>
        <translation>Saisissez l&apos;année de naissance, p. ex. 1961</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Enter the body mass in kilograms, e.g. 72.5</source>
        <translation>Saisissez la masse corporelle en kilogrammes, p. ex. 72,5</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Enter the height in metres, e.g. 1.72</source>
        <translation>Saisissez la taille en mètres, p. ex. 1,72</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Give both the minimum and the maximum in degrees, or neither</source>
        <translation>Donnez le minimum et le maximum en degrés, ou aucun des deux</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Saving…</source>
        <translation>Enregistrement…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Not saved: the database stayed busy (a session is being recorded?). Try again.</source>
        <translation>Non enregistré : la base de données est restée occupée (une séance en cours d&apos;enregistrement ?). Réessayez.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not saved: see the field in red.</source>
        <translation>Non enregistré : voyez le champ en rouge.</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Not saved: %1</source>
        <translation>Non enregistré : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::SubjectTableModel</name>
    <message>
        <location filename="../../ui/app/subjects/subject_table_model.cpp" line="+31"/>
        <source>device range</source>
        <translation>plage de l&apos;appareil</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 to %2</source>
        <translation>de %1 à %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>M</source>
        <translation>H</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>not given</source>
        <translation>non précisé</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left</source>
        <translation>gauche</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>droit</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 kg</source>
        <translation>%1 kg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>archived</source>
        <translation>archivé</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>active</source>
        <translation>actif</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Code</source>
        <translation>Code</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sex</source>
        <translation>Sexe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Born</source>
        <translation>Naissance</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Body mass</source>
        <translation>Masse corporelle</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Height</source>
        <translation>Taille</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dominant side</source>
        <translation>Côté dominant</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shoulder range</source>
        <translation>Plage de l&apos;épaule</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Elbow range</source>
        <translation>Plage du coude</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Status</source>
        <translation>État</translation>
    </message>
</context>
<context>
    <name>exo::ui::SubjectsPage</name>
    <message>
        <location filename="../../ui/app/subjects/subjects_page.cpp" line="+53"/>
        <source>Search subjects</source>
        <translation>Rechercher des sujets</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Search by code, year, side...</source>
        <translation>Rechercher par code, année, côté…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show archived</source>
        <translation>Afficher les archivés</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show archived subjects</source>
        <translation>Afficher les sujets archivés</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add subject...</source>
        <translation>Ajouter un sujet…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit...</source>
        <translation>Modifier…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+150"/>
        <source>Archive</source>
        <translation>Archiver</translation>
    </message>
    <message>
        <location line="-145"/>
        <source>Subjects</source>
        <translation>Sujets</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Sessions of the subject</source>
        <translation>Séances du sujet</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Learned weights of the subject</source>
        <translation>Paramètres appris du sujet</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Sessions</source>
        <translation>Séances</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Learned weights</source>
        <translation>Paramètres appris</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sessions and learned weights</source>
        <translation>Séances et paramètres appris</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint impedance</source>
        <translation>Impédance articulaire</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Could not read the subjects: %1</source>
        <translation>Impossible de lire les sujets : %1</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Unarchive</source>
        <translation>Désarchiver</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No subjects yet: use &quot;Add subject...&quot; to register the first one.</source>
        <translation>Aucun sujet pour l&apos;instant : utilisez « Ajouter un sujet… » pour enregistrer le premier.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a subject to see their sessions and learned weights.</source>
        <translation>Sélectionnez un sujet pour voir ses séances et ses paramètres appris.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>History of %1</source>
        <translation>Historique de %1</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Could not read the history: %1</source>
        <translation>Impossible de lire l&apos;historique : %1</translation>
    </message>
    <message>
        <location line="+124"/>
        <source>Not changed: %1</source>
        <translation>Non modifié : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::TrajectoryPreview</name>
    <message>
        <location filename="../../ui/app/exercises/trajectory_preview.cpp" line="+18"/>
        <source>Preview of the desired joint angles over the exercise</source>
        <translation>Aperçu des angles articulaires désirés sur la durée de l&apos;exercice</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: desired angle</source>
        <translation>%1 : angle désiré</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>angle</source>
        <translation>angle</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>q_des</source>
        <translation>q_des</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>range min</source>
        <translation>plage min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>range max</source>
        <translation>plage max</translation>
    </message>
</context>
<context>
    <name>exo::ui::UserBar</name>
    <message>
        <location filename="../../ui/app/accounts/user_bar.cpp" line="+19"/>
        <source>Lock</source>
        <translation>Verrouiller</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cover the window until you type your password again. A running session goes on.</source>
        <translation>Masque la fenêtre jusqu&apos;à ce que vous saisissiez de nouveau votre mot de passe. Une séance en cours continue.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Log out</source>
        <translation>Se déconnecter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accounts…</source>
        <translation>Comptes…</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Nobody is logged in</source>
        <translation>Personne n&apos;est connecté</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Logged in: %1</source>
        <translation>Connecté : %1</translation>
    </message>
</context>
<context>
    <name>exo::ui::WeightsHistoryModel</name>
    <message>
        <location filename="../../ui/app/subjects/weights_history_model.cpp" line="+35"/>
        <source>#%1</source>
        <translation>n° %1</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>not from a session</source>
        <translation>hors séance</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>#%1 (%2: not offered by default)</source>
        <translation>n° %1 (%2 : non proposé par défaut)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From session</source>
        <translation>Séance d’origine</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Saved</source>
        <translation>Enregistré le</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
</context>
<context>
    <name>exo::ui::WindowAccess</name>
    <message>
        <location filename="../../ui/app/window/window_access.cpp" line="+41"/>
        <source>Audit</source>
        <translation>Audit</translation>
    </message>
    <message>
        <location line="+23"/>
        <location line="+35"/>
        <source>Nobody is logged in. Log in to go on.</source>
        <translation>Personne n&apos;est connecté. Connectez-vous pour continuer.</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Locked by %1.</source>
        <translation>Verrouillé par %1.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A session is running: stop it before logging out, or lock the window.</source>
        <translation>Une séance est en cours : arrêtez-la avant de vous déconnecter, ou verrouillez la fenêtre.</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>The login could not be checked: %1</source>
        <translation>La connexion n&apos;a pas pu être vérifiée : %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>A session is running: only %1 or an administrator can unlock now.</source>
        <translation>Une séance est en cours : seul(e) %1 ou un administrateur peut déverrouiller maintenant.</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Unlock first to close ExoRehab.</source>
        <translation>Déverrouillez d&apos;abord pour fermer ExoRehab.</translation>
    </message>
</context>
<context>
    <name>exorehab</name>
    <message>
        <location filename="../../app/gui/main.cpp" line="+39"/>
        <source>ExoRehab cannot open its database</source>
        <translation>ExoRehab ne peut pas ouvrir sa base de données</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The database %1 cannot be opened:

%2</source>
        <translation>La base de données %1 ne peut pas être ouverte :

%2</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>

ExoRehab remembered this database from an earlier start with --db. To open another, start it with --db FILE or --db postgresql://HOST/DATABASE.</source>
        <translation>

ExoRehab a gardé cette base de données d&apos;un démarrage précédent avec --db. Pour en ouvrir une autre, démarrez-le avec --db FICHIER ou --db postgresql://HÔTE/BASE.</translation>
    </message>
</context>
</TS>
